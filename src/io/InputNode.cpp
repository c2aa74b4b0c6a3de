#include "blast/io/InputNode.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace blast::io {
namespace {
int lineOf(const YAML::Node &node) {
  const auto mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string joinChoices(const std::vector<std::string> &choices) {
  std::string out;
  for (const auto &choice : choices) {
    out += (out.empty() ? "" : " | ") + choice;
  }
  return out;
}

std::string joinKeys(const std::set<std::string> &keys) {
  std::string out;
  for (const auto &key : keys) {
    out += (out.empty() ? "" : ", ") + key;
  }
  return out;
}

// Edit distance, to point at the typo when a required key is missing.
std::size_t editDistance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// YAML that yaml-cpp reads leniently but a model file must not contain: a key written twice (the
// first would win silently), a key that is not a plain name, an empty value (it would take the
// default silently), a tag. Thrown as an InputError at the offending line.
// Aliases share nodes, so a small file can expand to billions of them: the walk counts what it
// visits and refuses a document past kMaxNodes.
constexpr long kMaxNodes = 2'000'000;
// yaml-cpp holds ~160 bytes per byte of text while it parses (a 9 MB list: 8 s and 1.4 GB before the
// walk above can refuse it), so a file past this size is refused before it is read. The largest
// model in models/ is 7 kB; 4 MiB leaves room for long polygons and tables.
constexpr std::uintmax_t kMaxFileBytes = 4U << 20U;

void checkStrict(const YAML::Node &node, const std::string &path, const std::string &file, long &visited) {
  if (++visited > kMaxNodes) {
    throw InputError(file, lineOf(node), path,
                     "the document expands to more than " + std::to_string(kMaxNodes) +
                         " values (aliases repeating blocks?); a model file is far smaller");
  }
  const auto where = [&](const std::string &key) { return path.empty() ? key : path + "." + key; };
  const std::string &tag = node.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") {
    throw InputError(file, lineOf(node), path,
                     "YAML tags ('" + tag + "') are not read; write the plain value");
  }
  if (node.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto &entry : node) {
      if (!entry.first.IsScalar()) {
        throw InputError(file, lineOf(entry.first), path,
                         "a key must be a plain name, not a list or a mapping");
      }
      const std::string &key = entry.first.Scalar();
      const auto [first, inserted] = seen.emplace(key, lineOf(entry.first));
      if (!inserted) {
        throw InputError(file, lineOf(entry.first), where(key),
                         "duplicate key (first written at line " + std::to_string(first->second) +
                             "); write each key once");
      }
      if (entry.second.IsNull()) {
        throw InputError(file, lineOf(entry.first), where(key),
                         "empty value; write a value or leave the key out for its default");
      }
      checkStrict(entry.second, where(key), file, visited);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      if (node[i].IsNull()) {
        throw InputError(file, lineOf(node[i]), item, "empty list entry");
      }
      checkStrict(node[i], item, file, visited);
    }
  }
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
} // namespace

InputNode::InputNode(const YAML::Node &node, std::shared_ptr<Document> document, std::string path)
    : node_(node), document_(std::move(document)), path_(std::move(path)) {}

InputNode InputNode::loadFile(const std::string &path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path, 0, "", "cannot open the file");
  }
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  const auto tooLarge = [&](const std::string &size) {
    return InputError(path, 0, "",
                      "the file has " + size + " bytes; a model file is at most " +
                          std::to_string(kMaxFileBytes) + " bytes (4 MiB), it is not read");
  };
  if (!error && bytes > kMaxFileBytes) {
    throw tooLarge(std::to_string(bytes));
  }
  // Read with the same bound: a pipe or a special file has no size to ask for beforehand.
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxFileBytes) {
    throw tooLarge("more than " + std::to_string(kMaxFileBytes));
  }
  return fromString(text, path);
}

InputNode InputNode::loadFile(const std::string &path, const std::vector<std::string> &overrides) {
  InputNode root = loadFile(path);
  for (const auto &assignment : overrides) {
    root.applyOverride(assignment);
  }
  return root;
}

void InputNode::applyOverride(const std::string &assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError(document_->file, 0, assignment, "an override must read PATH=VALUE");
  }
  const std::string path = assignment.substr(0, equals);
  const std::string value = assignment.substr(equals + 1);
  std::vector<std::string> parts;
  std::stringstream stream(path);
  for (std::string part; std::getline(stream, part, '.');) {
    parts.push_back(part);
  }
  // yaml-cpp nodes are references: rebind with reset(), since operator= would write into the tree.
  YAML::Node current;
  current.reset(node_);
  std::string walked;
  std::string readerPath; // the path as the readers name it: "conduits[0].friction"
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string &part = parts[i];
    walked += (walked.empty() ? "" : ".") + part;
    YAML::Node next;
    if (current.IsMap()) {
      readerPath += (readerPath.empty() ? "" : ".") + part;
      const YAML::Node &constCurrent = current;
      const YAML::Node found = constCurrent[part];
      if (found.IsDefined()) {
        next.reset(found);
      } else if (part.find_first_not_of("0123456789") == std::string::npos ||
                 (i + 1 < parts.size() &&
                  parts[i + 1].find_first_not_of("0123456789") == std::string::npos)) {
        // A list entry is never added: `--set charges.0.mass=...` needs the charge in the file.
        throw InputError(document_->file, lineOf(current), walked,
                         "no such list in the model, and --set adds no list entries (--set " + assignment +
                             ")");
      } else {
        // A key the file leaves at its default (or a block it leaves out) is added here; the
        // readers then take it as if written, and a key no reader asks for is refused by
        // checkUnknownKeys as unknown, with the keys allowed there.
        current[part] = i + 1 == parts.size() ? YAML::Node(value) : YAML::Node(YAML::NodeType::Map);
        document_->added[readerPath] = assignment;
        next.reset(current[part]);
        if (i + 1 == parts.size()) {
          return;
        }
      }
    } else if (current.IsSequence()) {
      bool found = false;
      for (std::size_t k = 0; k < current.size() && !found; ++k) {
        const YAML::Node entry = current[k];
        if ((entry.IsMap() && entry["name"] && entry["name"].IsScalar() && entry["name"].Scalar() == part) ||
            std::to_string(k) == part) {
          next.reset(entry);
          readerPath.append("[").append(std::to_string(k)).append("]");
          found = true;
        }
      }
      if (!found) {
        throw InputError(document_->file, lineOf(current), walked,
                         "no list entry with that name or index (--set " + assignment + ")");
      }
    } else {
      throw InputError(document_->file, lineOf(current), walked, "override path goes through a plain value");
    }
    if (i + 1 == parts.size()) {
      if (!next.IsScalar()) {
        throw InputError(document_->file, lineOf(next), walked,
                         "override must name a plain value, not a block");
      }
      next = value;
    }
    current.reset(next);
  }
}

InputNode InputNode::fromString(const std::string &text, const std::string &sourceName) {
  auto document = std::make_shared<Document>();
  document->file = sourceName;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      throw InputError(sourceName, lineOf(documents[1]), "",
                       "a second YAML document (after '---' or '...') would not be read; a model file is "
                       "one document");
    }
    YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
    if (!root.IsMap()) {
      throw InputError(sourceName, 1, "", "the document must be a mapping of keys to values");
    }
    long visited = 0;
    checkStrict(root, "", sourceName, visited);
    return {root, document, ""};
  } catch (const YAML::Exception &e) {
    throw InputError(sourceName, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
}

std::string InputNode::keyPath(const std::string &key) const {
  if (key.empty()) {
    return path_;
  }
  if (path_.empty()) {
    return key;
  }
  return path_ + "." + key;
}

const std::string &InputNode::file() const {
  return document_->file;
}
int InputNode::line() const {
  return lineOf(node_);
}

void InputNode::failAt(const YAML::Node &where, const std::string &key, const std::string &message) const {
  const int line = where.IsDefined() ? lineOf(where) : lineOf(node_);
  throw InputError(document_->file, line, keyPath(key), message);
}

void InputNode::fail(const std::string &key, const std::string &message) const {
  failAt(key.empty() ? node_ : lookup(key), key, message);
}

YAML::Node InputNode::lookup(const std::string &key) const {
  document_->askedKeys[path_].insert(key);
  if (!node_.IsMap()) {
    return YAML::Node(YAML::NodeType::Undefined);
  }
  // const access: never inserts a key into the document.
  const YAML::Node &constNode = node_;
  return constNode[key];
}

bool InputNode::has(const std::string &key) const {
  const YAML::Node value = lookup(key);
  return value.IsDefined() && !value.IsNull();
}

YAML::Node InputNode::require(const std::string &key) const {
  if (!node_.IsMap()) {
    failAt(node_, "", "expected a mapping with key '" + key + "'");
  }
  YAML::Node value = lookup(key);
  if (!value.IsDefined() || value.IsNull()) {
    std::string hint;
    for (const auto &entry : node_) {
      const auto present = entry.first.as<std::string>();
      if (present != key && editDistance(present, key) <= 2) {
        hint =
            " (did you mean it for '" + present + "' at line " + std::to_string(lineOf(entry.first)) + "?)";
      }
    }
    failAt(node_, key, "required key is missing" + hint);
  }
  return value;
}

double InputNode::toNumber(const YAML::Node &value, const std::string &key, const Range &range,
                           const std::string &unit) const {
  if (!value.IsScalar()) {
    failAt(value, key, "expected a number in " + range.describe() + " [" + unit + "]");
  }
  double number = 0.0;
  const std::string &raw = value.Scalar();
  std::size_t used = 0;
  try {
    number = std::stod(raw, &used);
  } catch (const std::exception &) {
    used = 0;
  }
  // std::stod would also read hexadecimal ("0x1p4"): a model file states decimal numbers.
  if (used == 0 || used != raw.size() || raw.find_first_of("xX") != std::string::npos) {
    failAt(value, key,
           "'" + raw + "' is not a number (in decimal); expected a value in " + range.describe() + " [" +
               unit + "]");
  }
  if (!std::isfinite(number) || !range.contains(number)) {
    failAt(value, key,
           "value " + formatNumber(number) + " is out of range; allowed " + range.describe() + " [" + unit +
               "]");
  }
  return number;
}

double InputNode::number(const std::string &key, const Range &range, const std::string &unit) const {
  describe(key, "(none)", range.describe(), unit);
  return toNumber(require(key), key, range, unit);
}

double InputNode::number(const std::string &key, double fallback, const Range &range,
                         const std::string &unit) const {
  describe(key, numberText(fallback), range.describe(), unit);
  return has(key) ? toNumber(lookup(key), key, range, unit) : fallback;
}

long InputNode::integer(const std::string &key, const Range &range) const {
  describe(key, "(none)", range.describe() + ", whole", "1");
  const YAML::Node value = require(key);
  const double number = toNumber(value, key, range, "1");
  if (std::floor(number) != number || std::fabs(number) > 1e15) {
    failAt(value, key, "expected a whole number in " + range.describe());
  }
  return static_cast<long>(number);
}

long InputNode::integer(const std::string &key, long fallback, const Range &range) const {
  const long value = has(key) ? integer(key, range) : fallback;
  describe(key, std::to_string(fallback), range.describe() + ", whole", "1"); // over the one without
  return value;
}

std::vector<double> InputNode::numbers(const std::string &key, const Range &range,
                                       const std::string &unit) const {
  describe(key, "(none)", "a list in " + range.describe(), unit);
  const YAML::Node value = require(key);
  if (!value.IsSequence()) {
    failAt(value, key, "expected a list of numbers in " + range.describe() + " [" + unit + "]");
  }
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(toNumber(value[i], key + "[" + std::to_string(i) + "]", range, unit));
  }
  return out;
}

bool InputNode::flag(const std::string &key) const {
  describe(key, "(none)", "true | false", "");
  const YAML::Node value = require(key);
  bool result = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) {
    failAt(value, key, "expected true or false");
  }
  return result;
}

bool InputNode::flag(const std::string &key, bool fallback) const {
  const bool value = has(key) ? flag(key) : fallback;
  describe(key, fallback ? "true" : "false", "true | false", "");
  return value;
}

std::string InputNode::text(const std::string &key) const {
  describe(key, "(none)", "text", "");
  const YAML::Node value = require(key);
  if (!value.IsScalar()) {
    failAt(value, key, "expected a text value");
  }
  return value.Scalar();
}

std::string InputNode::text(const std::string &key, const std::string &fallback) const {
  std::string value = has(key) ? text(key) : fallback;
  describe(key, "'" + fallback + "'", "text", "");
  return value;
}

std::string InputNode::choice(const std::string &key, const std::vector<std::string> &allowed) const {
  std::string value = text(key);
  describe(key, "(none)", joinChoices(allowed), "");
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) {
    return value;
  }
  std::string list;
  for (const auto &option : allowed) {
    list += (list.empty() ? "" : ", ") + option;
  }
  failAt(lookup(key), key, "'" + value + "' is not allowed; choose one of: " + list);
}

std::string InputNode::choice(const std::string &key, const std::string &fallback,
                              const std::vector<std::string> &allowed) const {
  std::string value = has(key) ? choice(key, allowed) : fallback;
  describe(key, fallback, joinChoices(allowed), "");
  return value;
}

void InputNode::describe(const std::string &key, const std::string &fallback, const std::string &allowed,
                         const std::string &unit) const {
  KeyDescription &entry = document_->catalogue[keyPath(key)];
  entry.path = keyPath(key);
  entry.fallback = fallback;
  entry.allowed = allowed;
  entry.unit = unit;
  const YAML::Node value = node_.IsMap() ? static_cast<const YAML::Node &>(node_)[key] : YAML::Node();
  entry.value = value.IsDefined() && value.IsScalar() ? value.Scalar() : std::string();
  if (value.IsDefined() && value.IsSequence()) {
    entry.value = "[" + std::to_string(value.size()) + " values]";
  }
}

std::vector<InputNode::KeyDescription> InputNode::keysRead() const {
  std::vector<KeyDescription> out;
  out.reserve(document_->catalogue.size());
  for (const auto &[path, entry] : document_->catalogue) {
    out.push_back(entry);
  }
  return out;
}

InputNode InputNode::child(const std::string &key) const {
  const YAML::Node value = require(key);
  if (!value.IsMap()) {
    failAt(value, key, "expected a mapping of keys to values");
  }
  return {value, document_, keyPath(key)};
}

std::optional<InputNode> InputNode::optionalChild(const std::string &key) const {
  if (!has(key)) {
    return std::nullopt;
  }
  return child(key);
}

std::vector<InputNode> InputNode::list(const std::string &key) const {
  const YAML::Node value = require(key);
  if (!value.IsSequence()) {
    failAt(value, key, "expected a list");
  }
  std::vector<InputNode> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string itemPath = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!value[i].IsMap()) {
      throw InputError(document_->file, lineOf(value[i]), itemPath, "expected a mapping of keys to values");
    }
    out.push_back(InputNode(value[i], document_, itemPath));
  }
  return out;
}

std::vector<InputNode> InputNode::optionalList(const std::string &key) const {
  return has(key) ? list(key) : std::vector<InputNode>{};
}

std::vector<std::string> InputNode::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap()) {
    for (const auto &entry : node_) {
      out.push_back(entry.first.as<std::string>());
    }
  }
  return out;
}

double InputNode::asNumber(const Range &range, const std::string &unit) const {
  return toNumber(node_, "", range, unit);
}

std::string InputNode::asText() const {
  if (!node_.IsScalar()) {
    failAt(node_, "", "expected a text value");
  }
  return node_.Scalar();
}

void InputNode::markRead(const std::string &key) const {
  document_->askedKeys[path_].insert(key);
  document_->opaque.insert(keyPath(key));
}

void InputNode::checkUnknownKeys() const {
  checkUnknownKeys(node_, path_);
}

void InputNode::checkUnknownKeys(const YAML::Node &node, const std::string &path) const {
  if (document_->opaque.count(path) != 0) {
    return;
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      checkUnknownKeys(node[i], path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) {
    return;
  }
  const auto asked = document_->askedKeys.find(path);
  for (const auto &entry : node) {
    const auto key = entry.first.as<std::string>();
    const std::string childPath = path.empty() ? key : path + "." + key;
    if (asked == document_->askedKeys.end() || asked->second.count(key) == 0) {
      const std::string allowed =
          asked == document_->askedKeys.end() ? std::string("none") : joinKeys(asked->second);
      const auto added = document_->added.find(childPath);
      if (added != document_->added.end()) {
        throw InputError(document_->file, lineOf(node), childPath,
                         "no such key in the model (--set " + added->second + "); allowed here: " + allowed);
      }
      throw InputError(document_->file, lineOf(entry.first), childPath,
                       "unknown key; allowed here: " + allowed);
    }
    checkUnknownKeys(entry.second, childPath);
  }
}

} // namespace blast::io
