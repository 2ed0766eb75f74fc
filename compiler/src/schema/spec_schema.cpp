// The assembler: the spec's top level, the keys every node shares and the shared
// definitions are written here; every kind's own keys come from the fragment beside its
// code.
#include "reef/compiler/schema/spec_schema.hpp"

#include "reef/compiler/lower/colour_pattern.hpp"
#include "reef/compiler/lower/creatures.hpp"
#include "reef/compiler/lower/settings.hpp"
#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler {

namespace {

using namespace schema;
using Kinds = std::vector<std::pair<std::string, KindSchema>>;

Json scale() {
  const Json factor = {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1000}};
  return {{"oneOf", Json::array({factor, array(factor, 3, 3)})},
          {"description",
           "Uniform scale factor or per-axis [sx, sy, sz], each above 0 (a mirror would turn the surface inside out)."},
          {"default", 1}};
}

Json transform() {
  return record("An affine transform: scale, then rotate about x, y, z, then translate.", {},
                {{"translate", vec3("Translation.", {0, 0, 0})},
                 {"rotate", vec3("Rotation in degrees about x, then y, then z.", {0, 0, 0})},
                 {"scale", scale()}});
}

Json material() {
  return record(
      "A part's surface material. Each triangle takes the material of the part that dominates the field at its centre; "
      "the parts together stay one closed surface. Translucency is written with KHR_materials_transmission, "
      "KHR_materials_volume and KHR_materials_ior, which viewers without them ignore (they draw the base colour, "
      "opaque).",
      {"name"}, material_properties());
}

// The definitions every kind refers to.
Json shared_definitions() {
  const Json coordinate = {{"type", "number"}, {"minimum", -1000000}, {"maximum", 1000000}};
  const Json count = {{"type", "integer"}, {"minimum", 1}, {"maximum", 10000}};
  const Json defs = {{"vec3", with(array(coordinate, 3, 3),
                        {{"description", "A point or vector [x, y, z] in the spec's units; y is up."}})},
          {"range", with(array({{"type", "number"}}, 2, 2), {{"description", "A closed interval [low, high]."}})},
          {"colour", {{"type", "string"}, {"pattern", "^#[0-9a-fA-F]{6}$"}, {"description", "An sRGB colour written #rrggbb."}}},
          {"pieces", {{"oneOf", Json::array({count, {{"const", "any"}}})},
                      {"description", "A number of separate pieces, from 1, or any."}}},
          {"transform", transform()},
          {"material", material()}};
  return with(defs, colour_pattern_definitions());
}

// A raw scene item's piece count. No default: one would be filled into nested nodes too,
// where the compiler refuses the key.
Json raw_pieces() {
  return ref("pieces",
             "Scene items only: how many separate pieces the item's mesh must have, or any. Without it a raw item may "
             "mesh to any number of pieces; with a number, any other count is an error. Refused on a node nested in an "
             "item.");
}

Json creature_pieces() {
  return {{"const", 1},
          {"description",
           "A creature is always one piece: only 1 is accepted, and a creature that falls apart is an error without it."}};
}

// The keys every node shares, first in each kind's properties.
Json common_keys(const std::string& kind, const std::string& desc) {
  return {{"kind", {{"const", kind}, {"description", desc}}},
          {"name", name("Name of the node: the glTF node name for a scene item, and how the tree dump refers to it.")},
          {"transform", ref("transform", "Moves the node: scale, then rotate, then translate.")},
          {"colour", colour("Colour of the whole subtree, as #rrggbb sRGB.")},
          {"material", ref("material",
                           "Material of the whole subtree, a part of its own in the glTF (a primitive with this "
                           "material); untagged parts take the wet skin.")}};
}

Json common(const std::string& kind, const std::string& desc) {
  return with(common_keys(kind, desc), colour_pattern_properties());
}

Json node(const std::string& kind, const KindSchema& k, const Json& pieces) {
  Json props = with(common(kind, k.description), k.properties);
  props["pieces"] = pieces;
  std::vector<std::string> required{"kind"};
  required.insert(required.end(), k.required.begin(), k.required.end());
  return {{"type", "object"},
          {"description", k.description},
          {"additionalProperties", false},
          {"required", required},
          {"properties", props}};
}

// A case of the node definition: a node of this kind is checked against its definition.
Json kind_case(const std::string& kind) {
  return {{"if", {{"properties", {{"kind", {{"const", kind}}}}}, {"required", Json::array({"kind"})}}},
          {"then", {{"$ref", "#/definitions/" + kind}}}};
}

// Adds each kind's definition and its case of the node definition, in `kinds` order.
void add_kinds(const Kinds& kinds, const Json& pieces, Json& defs, Json& names, Json& cases) {
  for (const auto& [kind, k] : kinds) {
    defs[kind] = node(kind, k, pieces);
    names.push_back(kind);
    cases.push_back(kind_case(kind));
  }
}

// A scene item: any node, or a bed (which only the scene list may hold).
Json scene_item(const Json& node_kinds) {
  Json kinds = node_kinds;
  kinds.push_back("bed");
  const auto when = [](const Json& kind) {
    return Json{{"properties", {{"kind", kind}}}, {"required", Json::array({"kind"})}};
  };
  return {{"type", "object"},
          {"description", "A scene item: a node, or a bed of creatures that expands into one item per creature."},
          {"required", Json::array({"kind"})},
          {"properties", {{"kind", {{"type", "string"}, {"enum", kinds}, {"description", "What the item is."}}}}},
          {"allOf", Json::array({{{"if", when({{"enum", node_kinds}})}, {"then", {{"$ref", "#/definitions/node"}}}},
                                 {{"if", when({{"const", "bed"}})}, {"then", {{"$ref", "#/definitions/bed"}}}}})}};
}

Json definitions() {
  Json defs = shared_definitions(), names = Json::array(), cases = Json::array();
  add_kinds(spec_kind_schemas(), raw_pieces(), defs, names, cases);
  add_kinds(pattern_schemas(), raw_pieces(), defs, names, cases);
  Kinds creatures_kinds;
  for (const CreatureEntry& c : creatures()) creatures_kinds.emplace_back(std::string(c.kind), c.schema());
  add_kinds(creatures_kinds, creature_pieces(), defs, names, cases);
  defs["node"] = {{"type", "object"},
                  {"description", "A scene node: a creature or a raw BlobTree node, selected by 'kind'."},
                  {"required", Json::array({"kind"})},
                  {"properties", {{"kind", {{"type", "string"}, {"enum", names}, {"description", "What the node is."}}}}},
                  {"allOf", cases}};
  defs["bed"] = bed_definition();
  defs["item"] = scene_item(names);
  return defs;
}

Json scene() {
  return {{"type", "array"},
          {"minItems", 1},
          {"maxItems", 64},
          {"items", {{"$ref", "#/definitions/item"}}},
          {"description",
           "The scene items; each is meshed on its own into one glTF node (a bed into one per creature, at most 10000 "
           "items in all)."}};
}

Json contact() {
  const Json item_name = {{"type", "string"}, {"minLength", 1}, {"maxLength", 64}, {"description", "A scene item's name."}};
  const Json between = {{"type", "array"},
                        {"minItems", 2},
                        {"maxItems", 2},
                        {"items", item_name},
                        {"description", "The names of the two scene items in contact."}};
  const Json one = record("One contact between two scene items.", {"between"},
                          {{"between", between},
                           {"band", num("Width of the bulge's propagation band around the contact, in field units (the "
                                        "iso value is 0.5).",
                                        {.def = 0.2, .exmin = 0, .max = 0.5})},
                           {"firm", with(item_name, {{"description",
                                                      "One of the two items that keeps its shape: the other yields to it, its "
                                                      "surface following the firm item's where they overlap (a soft body "
                                                      "against a firm one), with no bulge. Unset: both deform."}})}});
  return {{"type", "array"},
          {"maxItems", 64},
          {"default", Json::array()},
          {"description",
           "Scene items pressed against each other by precise contact (Cani-Gascuel 1993): where two items' fields "
           "overlap, each is deformed by the other so that their surfaces meet with no gap and no interpenetration, "
           "with a bulge around the contact; each item stays its own mesh."},
          {"items", one}};
}

Json top_level() {
  Json top = {{"$schema", {{"type", "string"}, {"description", "Where editors find this schema."}}},
              {"version", {{"const", 1}, {"description", "Spec format version; 1 is the only one."}}}};
  top = with(top, settings_properties());  // units, seed, mesh, output
  return with(top, {{"scene", scene()}, {"contact", contact()}, {"timeline", timeline_schema()}});
}

}  // namespace

nlohmann::ordered_json spec_schema() {
  return {{"$schema", "http://json-schema.org/draft-07/schema#"},
          {"$id", "https://reef.invalid/schema/reef.schema.json"},
          {"title", "Reef creature spec"},
          {"description", "A Reef spec: creatures and raw BlobTree nodes, compiled to a manifold glTF."},
          {"type", "object"},
          {"additionalProperties", false},
          {"required", Json::array({"version", "scene"})},
          {"properties", top_level()},
          {"definitions", definitions()}};
}

}  // namespace reef::compiler
