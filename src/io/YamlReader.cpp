#include "YamlReader.h"

#include "blast/core/Error.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <exception>
#include <map>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace blast::io {
namespace {
int lineOf(const YAML::Mark &mark) {
  return mark.line >= 0 ? mark.line + 1 : 0;
}

long countValues(const InputValue &value) {
  long count = 1;
  for (const auto &entry : value.entries) {
    count += countValues(entry.value);
  }
  for (const auto &item : value.items) {
    count += countValues(item);
  }
  return count;
}

// Builds the tree from yaml-cpp's events. Each open mapping or sequence is a frame; a new value
// goes into the innermost one. Pointers to open values stay valid: a value only gains children
// while it is innermost, and its parent gains no sibling until it is closed.
class TreeBuilder final : public YAML::EventHandler {
public:
  explicit TreeBuilder(std::string file) : file_(std::move(file)) {}

  InputValue takeRoot() { return std::move(root_); }
  // The first strict-reading error; parsing goes on without building, so that a YAML syntax
  // error anywhere in the file is reported first, as a reader expects.
  [[nodiscard]] std::exception_ptr refusal() const { return refusal_; }
  [[nodiscard]] bool hasRoot() const { return hasRoot_; }

  void OnDocumentStart(const YAML::Mark & /*mark*/) override {
    // A second document outranks what the first one broke: it is the error to fix first.
    if (++documents_ == 2) {
      refusal_ = nullptr;
    }
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark &mark, YAML::anchor_t anchor) override {
    guarded([&] {
      checkDocument(mark);
      if (isKeyPosition()) {
        fail(mark, pathHere(), "a key must be a plain name, not a list or a mapping");
      }
      if (!stack_.empty() && stack_.back().value->isMap()) {
        throw InputError(file_, stack_.back().keyLine, pathHere(),
                         "empty value; write a value or leave the key out for its default");
      }
      if (!stack_.empty()) {
        fail(mark, pathHere(), "empty list entry");
      }
      InputValue value;
      value.line = lineOf(mark);
      remember(anchor, place(std::move(value)));
    });
  }

  void OnAlias(const YAML::Mark &mark, YAML::anchor_t anchor) override {
    guarded([&] {
      checkDocument(mark);
      const auto found = anchors_.find(anchor);
      if (found == anchors_.end()) {
        fail(mark, pathHere(), "an alias refers to a block that contains it");
      }
      if (isKeyPosition()) {
        if (!found->second.first.isScalar()) {
          fail(mark, pathHere(), "a key must be a plain name, not a list or a mapping");
        }
        takeKey(found->second.first.scalar, lineOf(mark));
        return;
      }
      count(mark, found->second.second);
      (void)place(InputValue(found->second.first));
    });
  }

  void OnScalar(const YAML::Mark &mark, const std::string &tag, YAML::anchor_t anchor,
                const std::string &text) override {
    guarded([&] {
      checkDocument(mark);
      if (isKeyPosition()) {
        checkTag(mark, tag);
        takeKey(text, lineOf(mark));
        if (anchor != YAML::NullAnchor) {
          InputValue key;
          key.kind = InputValue::Kind::Scalar;
          key.scalar = text;
          anchors_[anchor] = {std::move(key), 1};
        }
        return;
      }
      checkTag(mark, tag);
      count(mark, 1);
      InputValue value;
      value.kind = InputValue::Kind::Scalar;
      value.line = lineOf(mark);
      value.scalar = text;
      value.quoted = tag == "!"; // yaml-cpp's tag of a quoted scalar ("?" for a plain one)
      remember(anchor, place(std::move(value)));
    });
  }

  void OnSequenceStart(const YAML::Mark &mark, const std::string &tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    guarded([&] { open(mark, tag, anchor, InputValue::Kind::Sequence); });
  }
  void OnSequenceEnd() override {
    guarded([&] { close(); });
  }

  void OnMapStart(const YAML::Mark &mark, const std::string &tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    guarded([&] { open(mark, tag, anchor, InputValue::Kind::Map); });
  }
  void OnMapEnd() override {
    guarded([&] { close(); });
  }

private:
  template <class Action> void guarded(const Action &action) {
    if (refusal_) {
      return;
    }
    try {
      action();
    } catch (const InputError &) {
      refusal_ = std::current_exception();
    }
  }

  struct Frame {
    InputValue *value = nullptr;
    YAML::anchor_t anchor = YAML::NullAnchor;
    bool expectKey = true; // maps: the next scalar is a key
    std::string key;       // maps: the key whose value comes next
    int keyLine = 0;
    std::unordered_map<std::string, int> seen; // large maps only: key -> line
  };
  static constexpr std::size_t kLinearKeySearch = 16;

  [[nodiscard]] bool isKeyPosition() const {
    return !stack_.empty() && stack_.back().value->isMap() && stack_.back().expectKey;
  }

  // The path of the value about to be placed, as the readers name it ("a.b[2].c"). An outer
  // frame holds an open block: its last key, or its last item.
  [[nodiscard]] std::string pathHere() const {
    std::string path;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame &frame = stack_[i];
      const bool innermost = i + 1 == stack_.size();
      if (frame.value->isMap()) {
        if (!innermost || !frame.expectKey) {
          path.append(path.empty() ? "" : ".").append(frame.key);
        }
      } else {
        path.append("[").append(std::to_string(frame.value->items.size() - (innermost ? 0 : 1))).append("]");
      }
    }
    return path;
  }

  [[noreturn]] void fail(const YAML::Mark &mark, const std::string &path, const std::string &message) const {
    throw InputError(file_, lineOf(mark), path, message);
  }

  // Refused at the second document's first value, the line a reader looks for.
  void checkDocument(const YAML::Mark &mark) const {
    if (documents_ > 1) {
      fail(mark, "",
           "a second YAML document (after '---' or '...') would not be read; a model file is one document");
    }
  }

  void checkTag(const YAML::Mark &mark, const std::string &tag) const {
    if (!tag.empty() && tag != "?" && tag != "!") {
      fail(mark, pathHere(), "YAML tags ('" + tag + "') are not read; write the plain value");
    }
  }

  void count(const YAML::Mark &mark, long values) {
    values_ += values;
    if (values_ > kMaxInputNodes) {
      fail(mark, pathHere(),
           "the document expands to more than " + std::to_string(kMaxInputNodes) +
               " values (aliases repeating blocks?); a model file is far smaller");
    }
  }

  void takeKey(const std::string &key, int line) {
    Frame &frame = stack_.back();
    const auto &entries = frame.value->entries;
    int firstLine = 0;
    if (entries.size() < kLinearKeySearch) {
      for (const auto &entry : entries) {
        if (entry.key == key) {
          firstLine = entry.line;
        }
      }
    } else {
      if (frame.seen.empty()) {
        for (const auto &entry : entries) {
          frame.seen.emplace(entry.key, entry.line);
        }
      }
      const auto [found, inserted] = frame.seen.emplace(key, line);
      firstLine = inserted ? 0 : found->second;
    }
    frame.key = key;
    frame.keyLine = line;
    frame.expectKey = false;
    if (firstLine != 0) {
      throw InputError(file_, line, pathHere(),
                       "duplicate key (first written at line " + std::to_string(firstLine) +
                           "); write each key once");
    }
  }

  // Puts a finished value where the innermost frame takes it; returns where it now lives.
  InputValue *place(InputValue value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      hasRoot_ = true;
      return &root_;
    }
    Frame &frame = stack_.back();
    if (frame.value->isSequence()) {
      frame.value->items.push_back(std::move(value));
      return &frame.value->items.back();
    }
    InputEntry entry;
    entry.key = frame.key;
    entry.line = frame.keyLine;
    entry.value = std::move(value);
    frame.value->entries.push_back(std::move(entry));
    frame.expectKey = true;
    return &frame.value->entries.back().value;
  }

  // An anchored block is kept as a copy for its aliases: the copy counts against the bound too, or
  // anchors nested around one large alias would hold many times what the tree counts.
  void remember(YAML::anchor_t anchor, const InputValue *value) {
    if (anchor != YAML::NullAnchor) {
      const long values = countValues(*value);
      values_ += values;
      if (values_ > kMaxInputNodes) {
        throw InputError(file_, value->line, pathHere(),
                         "the document expands to more than " + std::to_string(kMaxInputNodes) +
                             " values (aliases repeating blocks?); a model file is far smaller");
      }
      anchors_[anchor] = {*value, values};
    }
  }

  void open(const YAML::Mark &mark, const std::string &tag, YAML::anchor_t anchor, InputValue::Kind kind) {
    checkDocument(mark);
    if (isKeyPosition()) {
      fail(mark, pathHere(), "a key must be a plain name, not a list or a mapping");
    }
    checkTag(mark, tag);
    count(mark, 1);
    InputValue value;
    value.kind = kind;
    value.line = lineOf(mark);
    Frame frame;
    frame.value = place(std::move(value));
    frame.anchor = anchor;
    // place() flipped the parent map back to expecting a key; the new block fills in place.
    stack_.push_back(std::move(frame));
  }

  void close() {
    const Frame &frame = stack_.back();
    const InputValue *value = frame.value;
    const YAML::anchor_t anchor = frame.anchor;
    stack_.pop_back();
    remember(anchor, value);
  }

  std::string file_;
  std::vector<Frame> stack_;
  InputValue root_;
  bool hasRoot_ = false;
  std::exception_ptr refusal_;
  int documents_ = 0;
  long values_ = 0;
  std::map<YAML::anchor_t, std::pair<InputValue, long>> anchors_; // anchored value, its value count
};
} // namespace

InputValue readYamlDocument(const std::string &text, const std::string &file) {
  TreeBuilder builder(file);
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::Exception &e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  if (builder.refusal()) {
    std::rethrow_exception(builder.refusal());
  }
  InputValue root = builder.takeRoot();
  if (!builder.hasRoot() || !root.isMap()) {
    throw InputError(file, 1, "", "the document must be a mapping of keys to values");
  }
  return root;
}

bool yamlFlag(const std::string &scalar, bool &value) {
  return YAML::convert<bool>::decode(YAML::Node(scalar), value);
}

} // namespace blast::io
