#pragma once
// Checked access to a YAML model file. Every read names the key, its unit and the allowed
// range; any violation throws blast::InputError naming the file, the line and the key.
// Keys that were never asked for are reported by checkUnknownKeys() on the document root.
#include "blast/core/Range.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace blast::io {

struct InputValue;

class InputNode {
public:
  // Parses a file; a syntax error becomes an InputError with its line.
  static InputNode loadFile(const std::string &path);
  static InputNode fromString(const std::string &text, const std::string &sourceName);
  // Parses a file and applies overrides "PATH=VALUE" before anything reads it. PATH is
  // dot-separated; a list entry is named by its `name:` value or by its index
  // ("conduits.muzzle.friction=0.01", "charges.0.mass=0.005"). A key (or block) the file leaves
  // out is added; if no reader asks for it, checkUnknownKeys() refuses it. List entries must exist.
  static InputNode loadFile(const std::string &path, const std::vector<std::string> &overrides);

  [[nodiscard]] bool has(const std::string &key) const;

  // Numbers: the unit is for messages ("m^3", "Pa", "1" for dimensionless).
  [[nodiscard]] double number(const std::string &key, const Range &range, const std::string &unit) const;
  [[nodiscard]] double number(const std::string &key, double fallback, const Range &range,
                              const std::string &unit) const;
  [[nodiscard]] long integer(const std::string &key, const Range &range) const;
  [[nodiscard]] long integer(const std::string &key, long fallback, const Range &range) const;
  [[nodiscard]] std::vector<double> numbers(const std::string &key, const Range &range,
                                            const std::string &unit) const;
  [[nodiscard]] bool flag(const std::string &key) const;
  [[nodiscard]] bool flag(const std::string &key, bool fallback) const;
  [[nodiscard]] std::string text(const std::string &key) const;
  [[nodiscard]] std::string text(const std::string &key, const std::string &fallback) const;
  [[nodiscard]] std::vector<std::string> texts(const std::string &key) const;
  [[nodiscard]] std::string choice(const std::string &key, const std::vector<std::string> &allowed) const;
  [[nodiscard]] std::string choice(const std::string &key, const std::string &fallback,
                                   const std::vector<std::string> &allowed) const;

  // Sub-mappings and sequences of mappings.
  [[nodiscard]] InputNode child(const std::string &key) const;
  [[nodiscard]] std::optional<InputNode> optionalChild(const std::string &key) const;
  [[nodiscard]] std::vector<InputNode> list(const std::string &key) const;
  [[nodiscard]] std::vector<InputNode> optionalList(const std::string &key) const;
  // Keys of this mapping (e.g. a map of named items); marks none of them as read.
  [[nodiscard]] std::vector<std::string> keys() const;
  // Whether `key` holds a mapping (e.g. a table where a number may stand); marks nothing as read.
  [[nodiscard]] bool isMapping(const std::string &key) const;

  // The value of this node itself, when it is a scalar.
  [[nodiscard]] double asNumber(const Range &range, const std::string &unit) const;
  [[nodiscard]] std::string asText() const;

  // Throws an InputError located at `key` of this node (or at the node if key is empty).
  [[noreturn]] void fail(const std::string &key, const std::string &message) const;
  // Marks a whole subtree as read (for a block that another component parses itself).
  void markRead(const std::string &key) const;

  // Walks the document from this node; the first key nobody asked for is an error that
  // lists the keys that are allowed there.
  void checkUnknownKeys() const;

  // Every key a reader asked for so far with a typed read, in path order: its value in the file
  // (empty when left out), its default ("(none)" when the read has none), what is allowed and its
  // unit. With the readers run over a model, the keys that model takes; those of blocks it leaves
  // out are not read, so not listed.
  struct KeyDescription {
    std::string path;
    std::string value;
    std::string fallback;
    std::string allowed;
    std::string unit;
  };
  [[nodiscard]] std::vector<KeyDescription> keysRead() const;

  [[nodiscard]] int line() const;
  [[nodiscard]] const std::string &file() const;
  [[nodiscard]] const std::string &path() const { return path_; }
  [[nodiscard]] std::string keyPath(const std::string &key) const;

private:
  struct Document;
  InputNode(const InputValue *node, std::shared_ptr<Document> document, std::string path,
            const std::string *file);
  // The entries of a list written as {table: FILE}; read once, then kept. `file` becomes the table's.
  const InputValue &tableRows(const InputValue &block, const std::string &path,
                              const std::string *&file) const;
  void applyOverride(const std::string &assignment);
  [[nodiscard]] const InputValue *lookup(const std::string &key) const;
  [[nodiscard]] const InputValue &require(const std::string &key) const;
  [[nodiscard]] double toNumber(const InputValue &value, const std::string &key, const Range &range,
                                const std::string &unit) const;
  [[noreturn]] void failAt(const InputValue *where, const std::string &key, const std::string &message) const;
  void checkUnknownKeys(const InputValue &node, const std::string &path, const std::string &file) const;
  struct Read;
  void describe(const Read &read) const;

  const InputValue *node_;
  std::shared_ptr<Document> document_;
  std::string path_;
  const std::string *file_; // the file this node was read from: the model, or a table it names
  mutable int pathId_ = -1; // path_ interned in the document, once it is read from
};

} // namespace blast::io
