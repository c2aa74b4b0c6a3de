#pragma once
// The parsed model file as InputNode reads it: a tree of scalars, mappings and sequences, each
// with its line, plus what the readers asked of it (for checkUnknownKeys and keysRead).
// A value tree of our own instead of yaml-cpp's nodes: those are reference-counted handles with a
// shared memory pool, and building and freeing them was ~60 % of reading a 2 MB network file.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace blast::io {

struct InputEntry;

struct InputValue {
  enum class Kind { Null, Scalar, Map, Sequence };
  Kind kind = Kind::Null;
  int line = 0; // 1-based; 0 when unknown
  std::string scalar;
  bool quoted = false;             // a scalar written in quotes: a string, never a number
  std::vector<InputEntry> entries; // Kind::Map, in file order
  std::vector<InputValue> items;   // Kind::Sequence
  // What readers asked of a mapping: keys they asked for that it does not hold (defaults).
  mutable std::vector<std::string> askedAbsent;
  mutable bool opaque = false; // a block another component reads itself

  [[nodiscard]] bool isMap() const { return kind == Kind::Map; }
  [[nodiscard]] bool isSequence() const { return kind == Kind::Sequence; }
  [[nodiscard]] bool isScalar() const { return kind == Kind::Scalar; }
  [[nodiscard]] bool isNull() const { return kind == Kind::Null; }

  [[nodiscard]] const InputEntry *find(std::string_view key) const;
  [[nodiscard]] InputEntry *find(std::string_view key);
};

struct InputEntry {
  std::string key;
  int line = 0;
  InputValue value;
  mutable bool asked = false;
};

inline const InputEntry *InputValue::find(std::string_view key) const {
  for (const auto &entry : entries) {
    if (entry.key == key) {
      return &entry;
    }
  }
  return nullptr;
}

inline InputEntry *InputValue::find(std::string_view key) {
  for (auto &entry : entries) {
    if (entry.key == key) {
      return &entry;
    }
  }
  return nullptr;
}

} // namespace blast::io
