#include "ModelPath.h"

#include <sstream>
#include <vector>

namespace blast::calib {
namespace {
std::vector<std::string> split(const std::string &path) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) {
    parts.push_back(part);
  }
  return parts;
}

bool isIndex(const std::string &text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

// The node at `parts` (of any kind), or an undefined node with `problem` saying what is missing.
// `where` ends as the walked path in quotes.
YAML::Node walk(const YAML::Node &root, const std::vector<std::string> &parts, std::string &problem,
                std::string &where) {
  std::vector<YAML::Node> chain{root}; // yaml-cpp nodes are handles: keep each level alive
  where = "the model's top level";
  for (const auto &part : parts) {
    const YAML::Node &node = chain.back();
    YAML::Node next(YAML::NodeType::Undefined);
    if (part.empty()) {
      problem = "empty path segment";
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (node.IsMap()) {
      std::string keys;
      for (const auto &entry : node) {
        const auto key = entry.first.as<std::string>();
        if (key == part) {
          next.reset(entry.second);
        }
        keys += (keys.empty() ? "" : ", ") + key;
      }
      if (!next.IsDefined()) {
        problem = "no key '" + part + "' in " + where + " (keys there: " + keys + ")";
        return YAML::Node(YAML::NodeType::Undefined);
      }
    } else if (node.IsSequence()) {
      std::string names;
      for (std::size_t i = 0; i < node.size(); ++i) {
        const YAML::Node item = node[i];
        if (item.IsMap() && item["name"] && item["name"].IsScalar()) {
          const auto name = item["name"].as<std::string>();
          if (name == part) {
            next.reset(item);
          }
          names += (names.empty() ? "" : ", ") + name;
        }
      }
      if (!next.IsDefined() && isIndex(part) && std::stoul(part) < node.size()) {
        next.reset(node[std::stoul(part)]);
      }
      if (!next.IsDefined()) {
        problem = "no entry '" + part + "' in " + where + " (" + std::to_string(node.size()) + " entries" +
                  (names.empty() ? std::string() : ", named " + names) + ")";
        return YAML::Node(YAML::NodeType::Undefined);
      }
    } else {
      problem = where + " is a value, not a mapping or a list";
      return YAML::Node(YAML::NodeType::Undefined);
    }
    where = "'" + (where == "the model's top level" ? part : where.substr(1, where.size() - 2) + "." + part) +
            "'";
    chain.push_back(next);
  }
  return chain.back();
}
} // namespace

YAML::Node ModelPath::resolve(const YAML::Node &root, const std::string &path, std::string &problem) {
  const auto parts = split(path);
  if (parts.empty() || path.back() == '.') {
    problem = "empty path segment";
    return YAML::Node(YAML::NodeType::Undefined);
  }
  std::string where;
  YAML::Node value = walk(root, parts, problem, where);
  if (value.IsDefined() && !value.IsScalar()) {
    problem = where + " is not a single value";
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return value;
}

bool ModelPath::leftOut(const YAML::Node &root, const std::string &path) {
  auto parts = split(path);
  if (parts.empty() || path.back() == '.' || parts.back().empty() || isIndex(parts.back())) {
    return false;
  }
  const std::string key = parts.back();
  parts.pop_back();
  std::string problem;
  std::string where;
  const YAML::Node parent = walk(root, parts, problem, where);
  if (!parent.IsMap()) {
    return false;
  }
  for (const auto &entry : parent) {
    if (entry.first.as<std::string>() == key) {
      return false;
    }
  }
  return true;
}

} // namespace blast::calib
