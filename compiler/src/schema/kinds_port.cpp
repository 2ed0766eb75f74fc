// The raw node kinds' schemas, ported from the former Python generator until each kind
// describes its own parameters in runtime/.
#include "reef/compiler/schema/kind_schema.hpp"
#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler {

namespace {

using namespace schema;

const Json& kernel() {
  static const Json k = enumeration("Field kernel: wyvill (1-s)^3 or soft_objects (Wyvill, McPheeters, Wyvill 1986).",
                                    {"wyvill", "soft_objects"}, "wyvill");
  return k;
}

Json size(const std::string& desc) { return num(desc, {.exmin = 0, .max = 1000}); }

Json children(int min_items) {
  return with(array({{"$ref", "#/definitions/node"}}, min_items, 10000),
              {{"description", "The nodes combined by this operator."}});
}

KindSchema kind(const std::string& desc, Json props, std::vector<std::string> required) {
  return KindSchema{desc, std::move(props), std::move(required)};
}

void primitives(std::vector<std::pair<std::string, KindSchema>>& out) {
  out.emplace_back("point", kind("A sphere around a skeleton point.",
                                 {{"centre", vec3("The skeleton point.", {0, 0, 0})},
                                  {"radius", size("Surface radius: distance from the skeleton to the surface.")},
                                  {"kernel", kernel()}},
                                 {"radius"}));
  out.emplace_back("segment", kind("A capsule around a line segment (the paper's line primitive).",
                                   {{"a", vec3("First end of the skeleton segment.")},
                                    {"b", vec3("Second end of the skeleton segment.")},
                                    {"radius", size("Surface radius.")},
                                    {"kernel", kernel()}},
                                   {"a", "b", "radius"}));
  out.emplace_back(
      "cone", kind("A tapered segment: the offset of a round cone, so the blend band is uniform along it.",
                   {{"a", vec3("Wide end of the skeleton.")},
                    {"b", vec3("Narrow end of the skeleton.")},
                    {"radius_a", size("Surface radius at a.")},
                    {"radius_b", size("Surface radius at b.")},
                    {"support", num("Kernel support radius R; 0 derives it from the larger radius.",
                                    {.def = 0, .min = 0, .max = 1000})},
                    {"kernel", kernel()}},
                   {"a", "b", "radius_a", "radius_b"}));
  out.emplace_back("circle", kind("A torus: the skeleton is a circle.",
                                  {{"centre", vec3("Centre of the circle.", {0, 0, 0})},
                                   {"normal", vec3("Axis of the circle.", {0, 1, 0})},
                                   {"ring_radius", size("Radius of the skeleton circle.")},
                                   {"radius", size("Surface radius of the tube.")},
                                   {"kernel", kernel()}},
                                  {"ring_radius", "radius"}));
  out.emplace_back("disk", kind("A rounded slab: the skeleton is a filled disk.",
                                {{"centre", vec3("Centre of the disk.", {0, 0, 0})},
                                 {"normal", vec3("Axis of the disk.", {0, 1, 0})},
                                 {"radius", size("Visible radius of the slab.")},
                                 {"thickness", size("Visible thickness of the slab.")},
                                 {"kernel", kernel()}},
                                {"radius", "thickness"}));
  out.emplace_back(
      "cylinder",
      kind("A rounded cylinder.",
           {{"base", vec3("Centre of the bottom face.", {0, 0, 0})},
            {"axis", vec3("Direction from bottom to top.", {0, 1, 0})},
            {"height", size("Visible height.")},
            {"radius", size("Visible radius.")},
            {"rounding", size("Radius of the rounded edges: the distance from the skeleton to the surface.")},
            {"kernel", kernel()}},
           {"height", "radius", "rounding"}));
}

KindSchema combiner(const std::string& desc, int min_children = 1) {
  return kind(desc, {{"children", children(min_children)}}, {"children"});
}

void operators(std::vector<std::pair<std::string, KindSchema>>& out) {
  out.emplace_back("sum", combiner("Sum blend: F = sum of the children's fields."));
  out.emplace_back("ricci_blend",
                   kind("Ricci's super-elliptic blend (sum f^n)^(1/n): 1 is the sum, large n the union.",
                        {{"exponent", num("Blend exponent n.", {.def = 2, .min = 1, .max = 64})}, {"children", children(1)}},
                        {"children"}));
  out.emplace_back("union", combiner("CSG union: the largest field."));
  out.emplace_back("intersection", combiner("CSG intersection: the smallest field."));
  out.emplace_back("difference", combiner("CSG difference: the first child minus all the others.", 2));
  const Json pair = array({{"type", "integer"}, {"minimum", 0}}, 2, 2);
  out.emplace_back(
      "controlled_blend",
      kind("Controlled blending (Guy and Wyvill 1995): the value is the largest, over the groups of mutually "
           "neighbouring children in the blend graph (its maximal cliques), of the group's sum, so children that are "
           "not neighbours never add: for edges A-B and B-C, max(A + B, B + C).",
           {{"edges", {{"type", "array"},
                       {"items", pair},
                       {"default", Json::array()},
                       {"maxItems", 100000},
                       {"description", "Pairs [i, j] of child indices (from 0) that blend with each other."}}},
            {"children", children(1)}},
           {"children"}));
  out.emplace_back(
      "precise_contact",
      kind("Precise contact (Cani-Gascuel): the children press together along a contact surface, with no gap and no "
           "overlap, and bulge around it.",
           {{"band", num("Width of the bulging propagation band, in field units.", {.def = 0.2, .exmin = 0, .max = 0.5})},
            {"children", children(2)}},
           {"children"}));
}

KindSchema warp(const std::string& desc, Json props, std::vector<std::string> required) {
  props["child"] = ref("node", "The node this warp deforms.");
  return kind(desc, std::move(props), std::move(required));
}

void warps(std::vector<std::pair<std::string, KindSchema>>& out) {
  out.emplace_back(
      "bend", warp("Barr's bend of the y axis towards +z over a range of y.",
                   {{"angle", num("Total bend angle over the range, degrees.", {.min = -270, .max = 270})},
                    {"range", ref("range", "The [low, high] range of y that bends; outside it the shape continues rigidly.")}},
                   {"angle", "range", "child"}));
  out.emplace_back("twist", warp("Twist about the y axis.",
                                 {{"rate", num("Degrees of turn per unit of height.", {.min = -3600, .max = 3600})}},
                                 {"rate", "child"}));
  out.emplace_back("taper", warp("Taper along y: cross-sections scale by 1 + rate * y.",
                                 {{"rate", num("Change of scale per unit of height.", {.min = -100, .max = 100})}},
                                 {"rate", "child"}));
}

}  // namespace

std::vector<std::pair<std::string, KindSchema>> spec_kind_schemas() {
  std::vector<std::pair<std::string, KindSchema>> out;
  primitives(out);
  operators(out);
  warps(out);
  return out;
}

}  // namespace reef::compiler
