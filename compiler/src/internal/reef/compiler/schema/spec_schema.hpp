#pragma once
// The spec's JSON Schema, assembled from the fragments that live beside the code they
// describe: the node kinds (kind_schema.hpp), the patterns (lower/pattern_params.cpp), the
// creatures (each folder's schema.cpp, through the creature table) and the timeline
// (timeline/schema.cpp). check/schema.cpp validates against it and `reefc schema` prints it.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "reef/compiler/schema/kind_schema.hpp"

namespace reef::compiler {

// The whole schema, in the order `reefc schema` prints it.
nlohmann::ordered_json spec_schema();

// The patterns (ring, grid, phyllotaxis, scatter), in that order.
std::vector<std::pair<std::string, KindSchema>> pattern_schemas();

// The bed (lower/bed_params.cpp): a scene item, not a node.
nlohmann::ordered_json bed_definition();

// The top-level `timeline` object.
nlohmann::ordered_json timeline_schema();

}  // namespace reef::compiler
