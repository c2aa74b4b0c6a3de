#include "blast/io/InputNode.h"

#include "InputValue.h"
#include "TableReader.h"
#include "YamlReader.h"
#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace blast::io {
namespace {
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

// yaml-cpp holds ~160 bytes per byte of text while it parses (a 9 MB list: 8 s and 1.4 GB), so a
// file past this size is refused before it is read. The largest model in models/ is 7 kB; 4 MiB
// leaves room for long polygons and tables.
constexpr std::uintmax_t kMaxFileBytes = 4U << 20U;

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
} // namespace

// One typed read, kept as asked: its text (range, default) is made only when keysRead() is called.
struct InputNode::Read {
  enum class Kind { Number, Integer, Numbers, Flag, Text, Choice };
  Kind kind = Kind::Number;
  std::string key;
  Range range;
  bool hasFallback = false;
  double fallbackNumber = 0.0;
  std::string fallbackText; // Flag, Text, Choice
  std::string allowed;      // Choice
  std::string unit;

  static Read of(Kind kind, const std::string &key) {
    Read read;
    read.kind = kind;
    read.key = key;
    return read;
  }
  Read &&withRange(const Range &value) && {
    range = value;
    return std::move(*this);
  }
  Read &&withUnit(const std::string &value) && {
    unit = value;
    return std::move(*this);
  }
  Read &&withFallbackNumber(double value) && {
    hasFallback = true;
    fallbackNumber = value;
    return std::move(*this);
  }
  Read &&withFallbackText(std::string value) && {
    hasFallback = true;
    fallbackText = std::move(value);
    return std::move(*this);
  }
  Read &&withAllowed(std::string value) && {
    allowed = std::move(value);
    return std::move(*this);
  }
};

struct InputNode::Document {
  std::string file;
  InputValue root;
  std::map<std::string, std::string> added; // key path -> the --set that added it
  // Every typed read, in order, its texts interned: keysRead() describes them. Kept small, as a
  // network of 10^4 entries makes 10^5 reads; a deque, so nothing moves as it grows.
  struct StoredRead {
    Read::Kind kind = Read::Kind::Number;
    bool hasFallback = false;
    int path = 0; // of the mapping read from
    int key = 0;
    int unit = 0;
    int fallbackText = 0;
    int allowed = 0;
    const InputValue *node = nullptr;
    Range range;
    double fallbackNumber = 0.0;
  };
  std::deque<StoredRead> reads;
  std::vector<std::string> texts;
  std::unordered_map<std::string, int> textIds;

  int intern(const std::string &text) {
    if (text.empty()) {
      return 0; // texts[0], put there first
    }
    const auto [found, inserted] = textIds.try_emplace(text, static_cast<int>(texts.size()));
    if (inserted) {
      texts.push_back(text);
    }
    return found->second;
  }
  struct Table {
    std::string file;
    InputValue rows;
  };
  std::map<std::string, Table> tables; // path of a {table: FILE} list -> its entries
};

InputNode::InputNode(const InputValue *node, std::shared_ptr<Document> document, std::string path,
                     const std::string *file)
    : node_(node), document_(std::move(document)), path_(std::move(path)),
      file_(file != nullptr ? file : &document_->file) {}

const InputValue &InputNode::tableRows(const InputValue &block, const std::string &path,
                                       const std::string *&file) const {
  auto found = document_->tables.find(path);
  if (found == document_->tables.end()) {
    const InputEntry *name = block.find("table");
    if (name == nullptr || !name->value.isScalar() || block.entries.size() != 1) {
      throw InputError(*file, block.line, path, "expected a list, or {table: FILE.csv} alone");
    }
    name->asked = true;
    std::filesystem::path table(name->value.scalar);
    if (table.is_relative()) {
      table = std::filesystem::path(*file).parent_path() / table;
    }
    Document::Table loaded;
    loaded.file = table.lexically_normal().string();
    loaded.rows = readTableRows(loaded.file, path + ".table");
    found = document_->tables.emplace(path, std::move(loaded)).first;
  }
  file = &found->second.file;
  return found->second.rows;
}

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
  // Read with the same bound: a pipe or a special file has no size to ask for beforehand, so it
  // is read in pieces; a plain file in one piece of its size (one byte more shows it grew).
  std::string text;
  const std::size_t piece = error ? std::size_t{1} << 16U : static_cast<std::size_t>(bytes) + 1;
  while (in && text.size() <= kMaxFileBytes) {
    const std::size_t start = text.size();
    text.resize(start + piece);
    in.read(text.data() + start, static_cast<std::streamsize>(piece));
    text.resize(start + static_cast<std::size_t>(in.gcount()));
  }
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
  const auto isIndex = [](const std::string &part) {
    return part.find_first_not_of("0123456789") == std::string::npos;
  };
  // Overrides are applied before anything reads the tree, so it may still change here.
  InputValue *current = &document_->root;
  const std::string *file = &document_->file;
  std::string walked;
  std::string readerPath; // the path as the readers name it: "conduits[0].friction"
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string &part = parts[i];
    const bool last = i + 1 == parts.size();
    walked += (walked.empty() ? "" : ".") + part;
    InputValue *next = nullptr;
    const bool table = current->isMap() && current->entries.size() == 1 && current->entries[0].key == "table";
    if (table && part == "table" && document_->tables.count(readerPath) != 0) {
      throw InputError(*file, current->line, walked,
                       "an earlier --set read this table's entries; give --set " + walked +
                           "=... before them");
    }
    if (table && part != "table") {
      // A list written as a table: the entry is one of its lines.
      (void)tableRows(*current, readerPath, file);
      current = &document_->tables.at(readerPath).rows;
    }
    if (current->isMap()) {
      readerPath += (readerPath.empty() ? "" : ".") + part;
      if (InputEntry *found = current->find(part)) {
        next = &found->value;
      } else if (isIndex(part) || (!last && isIndex(parts[i + 1]))) {
        // A list entry is never added: `--set charges.0.mass=...` needs the charge in the file.
        throw InputError(*file, current->line, walked,
                         "no such list in the model, and --set adds no list entries (--set " + assignment +
                             ")");
      } else {
        // A key the file leaves at its default (or a block it leaves out) is added here; the
        // readers then take it as if written, and a key no reader asks for is refused by
        // checkUnknownKeys as unknown, with the keys allowed there.
        InputEntry added;
        added.key = part;
        added.value.kind = last ? InputValue::Kind::Scalar : InputValue::Kind::Map;
        added.value.scalar = last ? value : std::string();
        current->entries.push_back(std::move(added));
        document_->added[readerPath] = assignment;
        if (last) {
          return;
        }
        next = &current->entries.back().value;
      }
    } else if (current->isSequence()) {
      for (std::size_t k = 0; k < current->items.size() && next == nullptr; ++k) {
        InputValue &entry = current->items[k];
        const InputEntry *name = entry.isMap() ? entry.find("name") : nullptr;
        if ((name != nullptr && name->value.isScalar() && name->value.scalar == part) ||
            std::to_string(k) == part) {
          next = &entry;
          readerPath.append("[").append(std::to_string(k)).append("]");
        }
      }
      if (next == nullptr) {
        throw InputError(*file, current->line, walked,
                         "no list entry with that name or index (--set " + assignment + ")");
      }
    } else {
      throw InputError(*file, current->line, walked, "override path goes through a plain value");
    }
    if (last) {
      if (!next->isScalar()) {
        throw InputError(*file, next->line, walked, "override must name a plain value, not a block");
      }
      next->scalar = value;
      next->quoted = false; // the override's text, read as the value it spells
    }
    current = next;
  }
}

InputNode InputNode::fromString(const std::string &text, const std::string &sourceName) {
  auto document = std::make_shared<Document>();
  document->file = sourceName;
  document->texts.emplace_back(); // id 0: the empty text
  document->root = readYamlDocument(text, sourceName);
  const InputValue *root = &document->root;
  return {root, std::move(document), "", nullptr};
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
  return *file_;
}
int InputNode::line() const {
  return node_->line;
}

void InputNode::failAt(const InputValue *where, const std::string &key, const std::string &message) const {
  throw InputError(*file_, where != nullptr ? where->line : node_->line, keyPath(key), message);
}

void InputNode::fail(const std::string &key, const std::string &message) const {
  failAt(key.empty() ? node_ : lookup(key), key, message);
}

const InputValue *InputNode::lookup(const std::string &key) const {
  if (!node_->isMap()) {
    return nullptr;
  }
  if (const InputEntry *entry = node_->find(key)) {
    entry->asked = true;
    return &entry->value;
  }
  auto &absent = node_->askedAbsent;
  if (std::find(absent.begin(), absent.end(), key) == absent.end()) {
    absent.push_back(key);
  }
  return nullptr;
}

bool InputNode::has(const std::string &key) const {
  const InputValue *value = lookup(key);
  return value != nullptr && !value->isNull();
}

bool InputNode::isMapping(const std::string &key) const {
  const InputEntry *entry = node_->isMap() ? node_->find(key) : nullptr;
  return entry != nullptr && entry->value.isMap();
}

const InputValue &InputNode::require(const std::string &key) const {
  if (!node_->isMap()) {
    failAt(node_, "", "expected a mapping with key '" + key + "'");
  }
  const InputValue *value = lookup(key);
  if (value == nullptr || value->isNull()) {
    std::string hint;
    for (const auto &entry : node_->entries) {
      // (not for keys of one or two letters: `a` and `b` are two keys, not one misspelt)
      if (entry.key != key && key.size() > 2 && editDistance(entry.key, key) <= 2) {
        hint = " (did you mean it for '" + entry.key + "' at line " + std::to_string(entry.line) + "?)";
      }
    }
    failAt(node_, key, "required key is missing" + hint);
  }
  return *value;
}

double InputNode::toNumber(const InputValue &value, const std::string &key, const Range &range,
                           const std::string &unit) const {
  if (!value.isScalar()) {
    failAt(&value, key, "expected a number in " + range.describe() + " [" + unit + "]");
  }
  if (value.quoted) {
    failAt(&value, key,
           "'" + value.scalar + "' is in quotes, a string; write the number without them: a value in " +
               range.describe() + " [" + unit + "]");
  }
  double number = 0.0;
  const std::string &raw = value.scalar;
  std::size_t used = 0;
  try {
    number = std::stod(raw, &used);
  } catch (const std::exception &) {
    used = 0;
  }
  // std::stod would also read hexadecimal ("0x1p4"): a model file states decimal numbers.
  if (used == 0 || used != raw.size() || raw.find_first_of("xX") != std::string::npos) {
    failAt(&value, key,
           "'" + raw + "' is not a number (in decimal); expected a value in " + range.describe() + " [" +
               unit + "]");
  }
  if (!std::isfinite(number) || !range.contains(number)) {
    failAt(&value, key,
           "value " + formatNumber(number) + " is out of range; allowed " + range.describe() + " [" + unit +
               "]");
  }
  return number;
}

double InputNode::number(const std::string &key, const Range &range, const std::string &unit) const {
  describe(Read::of(Read::Kind::Number, key).withRange(range).withUnit(unit));
  return toNumber(require(key), key, range, unit);
}

double InputNode::number(const std::string &key, double fallback, const Range &range,
                         const std::string &unit) const {
  describe(Read::of(Read::Kind::Number, key).withRange(range).withFallbackNumber(fallback).withUnit(unit));
  const InputValue *value = lookup(key);
  return value != nullptr ? toNumber(*value, key, range, unit) : fallback;
}

long InputNode::integer(const std::string &key, const Range &range) const {
  describe(Read::of(Read::Kind::Integer, key).withRange(range));
  const InputValue &value = require(key);
  const double number = toNumber(value, key, range, "1");
  if (std::floor(number) != number || std::fabs(number) > 1e15) {
    failAt(&value, key, "expected a whole number in " + range.describe());
  }
  return static_cast<long>(number);
}

long InputNode::integer(const std::string &key, long fallback, const Range &range) const {
  const long value = has(key) ? integer(key, range) : fallback;
  describe(Read::of(Read::Kind::Integer, key)
               .withRange(range)
               .withFallbackNumber(static_cast<double>(fallback))); // over the one without
  return value;
}

std::vector<double> InputNode::numbers(const std::string &key, const Range &range,
                                       const std::string &unit) const {
  describe(Read::of(Read::Kind::Numbers, key).withRange(range).withUnit(unit));
  const InputValue &value = require(key);
  if (!value.isSequence()) {
    failAt(&value, key, "expected a list of numbers in " + range.describe() + " [" + unit + "]");
  }
  std::vector<double> out;
  out.reserve(value.items.size());
  for (std::size_t i = 0; i < value.items.size(); ++i) {
    out.push_back(toNumber(value.items[i], key + "[" + std::to_string(i) + "]", range, unit));
  }
  return out;
}

bool InputNode::flag(const std::string &key) const {
  describe(Read::of(Read::Kind::Flag, key));
  const InputValue &value = require(key);
  bool result = false;
  if (!value.isScalar() || !yamlFlag(value.scalar, result)) {
    failAt(&value, key, "expected true or false");
  }
  return result;
}

bool InputNode::flag(const std::string &key, bool fallback) const {
  const bool value = has(key) ? flag(key) : fallback;
  describe(Read::of(Read::Kind::Flag, key).withFallbackText(fallback ? "true" : "false"));
  return value;
}

std::string InputNode::text(const std::string &key) const {
  describe(Read::of(Read::Kind::Text, key));
  const InputValue &value = require(key);
  if (!value.isScalar()) {
    failAt(&value, key, "expected a text value");
  }
  return value.scalar;
}

std::string InputNode::text(const std::string &key, const std::string &fallback) const {
  std::string value = has(key) ? text(key) : fallback;
  describe(Read::of(Read::Kind::Text, key).withFallbackText("'" + fallback + "'"));
  return value;
}

std::vector<std::string> InputNode::texts(const std::string &key) const {
  describe(Read::of(Read::Kind::Text, key));
  const InputValue &value = require(key);
  if (!value.isSequence()) {
    failAt(&value, key, "expected a list of text values");
  }
  std::vector<std::string> out;
  for (const auto &item : value.items) {
    if (!item.isScalar()) {
      failAt(&item, key, "expected a list of text values");
    }
    out.push_back(item.scalar);
  }
  return out;
}

std::string InputNode::choice(const std::string &key, const std::vector<std::string> &allowed) const {
  std::string value = text(key);
  describe(Read::of(Read::Kind::Choice, key).withAllowed(joinChoices(allowed)));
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
  describe(Read::of(Read::Kind::Choice, key).withFallbackText(fallback).withAllowed(joinChoices(allowed)));
  return value;
}

void InputNode::describe(const Read &read) const {
  Document &document = *document_;
  if (pathId_ < 0) {
    pathId_ = document.intern(path_);
  }
  const int key = document.intern(read.key);
  // A read with a default re-describes the key its plain read just described: it replaces it.
  const bool again = !document.reads.empty() && document.reads.back().node == node_ &&
                     document.reads.back().key == key && document.reads.back().path == pathId_;
  Document::StoredRead &stored = again ? document.reads.back() : document.reads.emplace_back();
  stored.kind = read.kind;
  stored.hasFallback = read.hasFallback;
  stored.path = pathId_;
  stored.key = key;
  stored.unit = document.intern(read.unit);
  stored.fallbackText = document.intern(read.fallbackText);
  stored.allowed = document.intern(read.allowed);
  stored.node = node_;
  stored.range = read.range;
  stored.fallbackNumber = read.fallbackNumber;
}

std::vector<InputNode::KeyDescription> InputNode::keysRead() const {
  std::map<std::string, KeyDescription> catalogue; // key path -> what its last reader takes
  const auto text = [&](int id) -> const std::string & {
    return document_->texts[static_cast<std::size_t>(id)];
  };
  for (const Document::StoredRead &read : document_->reads) {
    const std::string &nodePath = text(read.path);
    const std::string &key = text(read.key);
    KeyDescription entry;
    entry.path = nodePath.empty() ? key : nodePath + "." + key;
    entry.unit = text(read.unit);
    // Flags, texts and choices keep their default as written.
    entry.fallback = !read.hasFallback ? "(none)" : text(read.fallbackText);
    switch (read.kind) {
    case Read::Kind::Number:
      entry.fallback = read.hasFallback ? numberText(read.fallbackNumber) : "(none)";
      entry.allowed = read.range.describe();
      break;
    case Read::Kind::Integer:
      entry.fallback = read.hasFallback ? std::to_string(static_cast<long>(read.fallbackNumber)) : "(none)";
      entry.allowed = read.range.describe() + ", whole";
      entry.unit = "1";
      break;
    case Read::Kind::Numbers:
      entry.allowed = "a list in " + read.range.describe();
      break;
    case Read::Kind::Flag:
      entry.allowed = "true | false";
      break;
    case Read::Kind::Text:
      entry.allowed = "text";
      break;
    case Read::Kind::Choice:
      entry.allowed = text(read.allowed);
      break;
    }
    const InputEntry *value = read.node->isMap() ? read.node->find(key) : nullptr;
    if (value != nullptr && value->value.isScalar()) {
      entry.value = value->value.scalar;
    } else if (value != nullptr && value->value.isSequence()) {
      entry.value = "[" + std::to_string(value->value.items.size()) + " values]";
    }
    catalogue[entry.path] = std::move(entry);
  }
  std::vector<KeyDescription> out;
  out.reserve(catalogue.size());
  for (auto &[path, entry] : catalogue) {
    out.push_back(std::move(entry));
  }
  return out;
}

InputNode InputNode::child(const std::string &key) const {
  const InputValue &value = require(key);
  if (!value.isMap()) {
    failAt(&value, key, "expected a mapping of keys to values");
  }
  return {&value, document_, keyPath(key), file_};
}

std::optional<InputNode> InputNode::optionalChild(const std::string &key) const {
  if (!has(key)) {
    return std::nullopt;
  }
  return child(key);
}

std::vector<InputNode> InputNode::list(const std::string &key) const {
  const InputValue *list = &require(key);
  const std::string listPath = keyPath(key);
  const std::string *file = file_;
  if (list->isMap()) {
    list = &tableRows(*list, listPath, file);
  }
  if (!list->isSequence()) {
    failAt(list, key, "expected a list, or {table: FILE.csv}");
  }
  const InputValue &value = *list;
  std::vector<InputNode> out;
  out.reserve(value.items.size());
  for (std::size_t i = 0; i < value.items.size(); ++i) {
    std::string itemPath = listPath + "[" + std::to_string(i) + "]";
    if (!value.items[i].isMap()) {
      throw InputError(*file, value.items[i].line, itemPath, "expected a mapping of keys to values");
    }
    out.push_back(InputNode(&value.items[i], document_, std::move(itemPath), file));
  }
  return out;
}

std::vector<InputNode> InputNode::optionalList(const std::string &key) const {
  return has(key) ? list(key) : std::vector<InputNode>{};
}

std::vector<std::string> InputNode::keys() const {
  std::vector<std::string> out;
  for (const auto &entry : node_->entries) {
    out.push_back(entry.key);
  }
  return out;
}

double InputNode::asNumber(const Range &range, const std::string &unit) const {
  return toNumber(*node_, "", range, unit);
}

std::string InputNode::asText() const {
  if (!node_->isScalar()) {
    failAt(node_, "", "expected a text value");
  }
  return node_->scalar;
}

void InputNode::markRead(const std::string &key) const {
  if (const InputValue *value = lookup(key)) {
    value->opaque = true;
  }
}

void InputNode::checkUnknownKeys() const {
  checkUnknownKeys(*node_, path_, *file_);
}

void InputNode::checkUnknownKeys(const InputValue &node, const std::string &path,
                                 const std::string &file) const {
  if (node.opaque) {
    return;
  }
  if (node.isSequence()) {
    for (std::size_t i = 0; i < node.items.size(); ++i) {
      checkUnknownKeys(node.items[i], path + "[" + std::to_string(i) + "]", file);
    }
    return;
  }
  if (!node.isMap()) {
    return;
  }
  for (const auto &entry : node.entries) {
    const auto childPath = [&] { return path.empty() ? entry.key : path + "." + entry.key; };
    if (!entry.asked) {
      std::set<std::string> asked(node.askedAbsent.begin(), node.askedAbsent.end());
      for (const auto &other : node.entries) {
        if (other.asked) {
          asked.insert(other.key);
        }
      }
      const std::string allowed = asked.empty() ? std::string("none") : joinKeys(asked);
      const auto added = document_->added.find(childPath());
      if (added != document_->added.end()) {
        throw InputError(file, node.line, childPath(),
                         "no such key in the model (--set " + added->second + "); allowed here: " + allowed);
      }
      throw InputError(file, entry.line, childPath(), "unknown key; allowed here: " + allowed);
    }
    if (entry.value.isMap() || entry.value.isSequence()) {
      checkUnknownKeys(entry.value, childPath(), file);
    }
  }
  const auto table = document_->tables.find(path);
  if (table != document_->tables.end()) {
    checkUnknownKeys(table->second.rows, path, table->second.file);
  }
}

} // namespace blast::io
