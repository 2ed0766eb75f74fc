#pragma once
// The schema of every node kind a spec may write, from the kinds' own descriptions: the
// generator wraps each in the properties every node shares (kind, name, transform, colour,
// material, pieces).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace reef::compiler {

struct KindSchema {
  std::string description;            // the kind's one-line description
  nlohmann::ordered_json properties;  // its own keys in order, children/child last; not the shared ones
  std::vector<std::string> required;  // its required keys, without "kind"
};

// In the order of the tree's kind list; affine is left out (a spec writes it as `transform`).
std::vector<std::pair<std::string, KindSchema>> spec_kind_schemas();

}  // namespace reef::compiler
