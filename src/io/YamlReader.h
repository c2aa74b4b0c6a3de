#pragma once
// A YAML model file read into an InputValue tree through yaml-cpp's event parser, strictly:
// one document whose root is a mapping; no key written twice, no key that is not a plain name, no
// empty value or list entry (it would take a default silently), no tag. Aliases are expanded, at
// most kMaxNodes values in all. Anything else throws an InputError naming the file and line.
#include "InputValue.h"

#include <string>

namespace blast::io {

// Aliases share blocks, so a small file can expand to billions of values.
constexpr long kMaxInputNodes = 2'000'000;

[[nodiscard]] InputValue readYamlDocument(const std::string &text, const std::string &file);

// The value a plain scalar means as YAML 1.2 core flags do in yaml-cpp (true/yes/on/...); false
// when it is not a flag.
[[nodiscard]] bool yamlFlag(const std::string &scalar, bool &value);

} // namespace blast::io
