#pragma once
// Resolves a `--set` path ("conduits.muzzle.friction", "charges.0.mass") in a model's YAML
// tree, following the contract of `blastfdem run --set`: dot-separated keys, a list entry
// addressed by its `name:` value or by its index.
#include <yaml-cpp/yaml.h>

#include <string>

namespace blast::calib {

class ModelPath {
public:
  // The scalar at `path`, or an undefined node; `problem` then says what is missing and
  // which keys or names exist there.
  static YAML::Node resolve(const YAML::Node &root, const std::string &path, std::string &problem);
  // True when `path` names a key its mapping leaves out (at its default): `run --set` adds such a
  // key, and the model's reader refuses it if it does not know it.
  static bool leftOut(const YAML::Node &root, const std::string &path);
};

} // namespace blast::calib
