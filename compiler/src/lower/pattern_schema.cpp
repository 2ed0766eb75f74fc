// The patterns' schemas: each is expanded at lowering (pattern.cpp) into ordinary nodes, one
// per copy of `child`.
#include "reef/compiler/schema/spec_schema.hpp"
#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler {

namespace {

using namespace schema;

Json vary_item() {
  const auto bound = [](const char* desc, int low) { return num(desc, {.min = low, .max = 1000000}); };
  return record(
      "One numeric field of the template and how it varies: {min, max} draws a value per copy; {noise, frequency} adds "
      "coherent noise over the copies' positions.",
      {"field"},
      {{"field", {{"type", "string"},
                  {"pattern", "^/"},
                  {"minLength", 2},
                  {"maxLength", 256},
                  {"description", "JSON pointer into the template to a number, e.g. /radius or /b/1."}}},
       {"min", bound("Low end of the per-copy draw.", -1000000)},
       {"max", bound("High end of the per-copy draw.", -1000000)},
       {"noise", bound("Amplitude of coherent noise added to the template's value.", 0)},
       {"frequency",
        num("Frequency of the noise over the copies' positions, per unit length.", {.def = 1, .exmin = 0, .max = 1000})}});
}

Json vary() {
  return {{"type", "array"},
          {"maxItems", 64},
          {"default", Json::array()},
          {"description",
           "Per-copy variation of the template's numeric fields, from Reef's seeded generator: the same seed gives the "
           "same copies."},
          {"items", vary_item()}};
}

Json join(bool with_base) {
  if (!with_base)
    return enumeration("How copies join: sum (they blend with each other), union (they never blend).", {"sum", "union"},
                       "union");
  return enumeration(
      "How copies join: sum (they blend with each other), union (they never blend), or controlled: each copy blends "
      "with the node it sits on and never with another copy (controlled blending with the graph on-copy, which is the "
      "sum of on and the union of the copies).",
      {"sum", "union", "controlled"}, "union");
}

// Every pattern ends with how its copies join, its seed, their variation and the template.
KindSchema pattern(const std::string& desc, Json props, bool with_base, std::vector<std::string> required) {
  props["join"] = join(with_base);
  props["seed"] = seed("Seed of this pattern's randomness, mixed with the spec's seed.", 0);
  props["vary"] = vary();
  props["child"] =
      ref("node", "The node copied: each copy is placed by the pattern and may vary (see vary).");
  return KindSchema{desc, std::move(props), std::move(required)};
}

Json range_with_default(const Json& def, const std::string& desc) {
  return {{"$ref", "#/definitions/range"}, {"default", def}, {"description", desc}};
}

KindSchema ring() {
  return pattern(
      "Copies of child evenly around an axis.",
      {{"count", num("Number of copies.", {.min = 1, .max = 10000, .integer = true})},
       {"radius", num("Distance of each copy from the axis.", {.min = 0, .max = 100000})},
       {"centre", vec3("A point of the axis.", {0, 0, 0})},
       {"axis", vec3("Direction of the axis.", {0, 1, 0})},
       {"start_angle", num("Angle of the first copy about the axis, degrees, from the axis's reference direction.",
                           {.def = 0, .min = -360, .max = 360})},
       {"orient", boolean("Turn each copy with the ring, so that its +x points away from the axis; otherwise only move it.",
                          true)}},
      false, {"count", "radius", "child"});
}

KindSchema grid() {
  return pattern("Copies of child on a rectangular grid, or along a line (counts [n, 1, 1]).",
                 {{"counts", with(array({{"type", "integer"}, {"minimum", 1}, {"maximum", 10000}}, 3, 3),
                                  {{"description", "Copies along x, y and z."}})},
                  {"spacing", vec3("Distance between neighbouring copies along x, y and z.", {1, 1, 1})},
                  {"centre", vec3("Centre of the grid.", {0, 0, 0})}},
                 false, {"counts", "child"});
}

Json profile() {
  return {{"type", "array"},
          {"minItems", 2},
          {"maxItems", 256},
          {"items", array({{"type", "number"}, {"minimum", -100000}, {"maximum", 100000}}, 2, 2)},
          {"description",
           "The generating curve as [radius, height] points, in the order placement goes (the first ring is at the first "
           "point). Its normal, along which copies turn, is the curve's direction turned a quarter-turn clockwise in the "
           "(radius, height) plane: a profile from the rim inward over a top faces up."}};
}

Json cycles() {
  const Json counts = array({{"type", "integer"}, {"minimum", 1}, {"maximum", 10000}}, 1, 64);
  return {{"oneOf", Json::array({counts, {{"const", "fill"}}})},
          {"default", "fill"},
          {"description",
           "Copies per cycle, in the order placed; or fill: rings are added until there is no more room on the curve, "
           "and the counts emerge."}};
}

Json phyllotaxis_placement() {
  return {
      {"profile", profile()},
      {"onto", ref("node",
                 "Instead of a profile: the node whose surface the copies sit on, read as a surface of revolution about "
                 "the vertical line through its box's centre, from its bottom up; each copy is moved onto the real "
                 "surface by surface search. It is part of the pattern's result.")},
      {"span", range_with_default({0, 1}, "[start, end] of the curve where copies go, as fractions of its length: the "
                                          "first ring is centred at start, and no copy reaches past end.")},
      {"divergence_angle",
       divergence_angle("Angle between successive copies, degrees; 'golden' is the exact 137.50776...")},
      {"cycles", cycles()},
      {"size", num("Collision radius of a copy: two copies' centres stay at least the sum of their sizes apart.",
                   {.exmin = 0, .max = 100000})},
      {"cycle_scale",
       with(array({{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 100}}, 0, 64),
            {{"default", Json::array()},
             {"description", "Scale of each cycle's copies and of their size, in the order placed; the last value holds "
                             "for later cycles (none: 1)."}})}};
}

KindSchema phyllotaxis() {
  Json props = phyllotaxis_placement();
  props["epsilon"] = num("Step along the curve when a ring is still full after a diameter's step, as a fraction of size.",
                         {.def = 0.1, .exmin = 0, .max = 10});
  props["irregularity"] = num(
      "Largest offset of a copy from its phyllotactic place, along the curve and around the axis, in copy sizes "
      "(coherent noise over the surface, as the anemone's crown): the last listed cycle gets all of it, the first a "
      "quarter, the cycles between in proportion; with fill, the first ring all of it and the fourth on a quarter.",
      {.def = 0, .min = 0, .max = 1});
  props["orient"] = boolean(
      "Turn each copy so that its +y is the surface normal and its +x points back along the curve; otherwise only move "
      "it.",
      true);
  return pattern(
      "Copies of child placed by the paper's modified collision-based phyllotaxis (sections 2.3 and 5.1; the same "
      "placement as the anemone's crown) on a surface of revolution about the y axis: each new copy sits at the next "
      "multiple of the divergence angle on the current ring; when it collides, the rest of the ring is searched, and a "
      "full ring moves placement along the generating curve by a copy's diameter (then by epsilon). The surface is a "
      "generating curve (profile) or the surface of another node (onto), found by surface search.",
      std::move(props), true, {"size", "child"});
}

KindSchema scatter() {
  return pattern(
      "Copies of child over the surface of another node with a minimum spacing, each moved onto the surface by surface "
      "search and pushed in by a seeded offset: the star's bump method (section 5.2), which the leather star's bumps "
      "use too.",
      {{"onto", ref("node", "The node the copies sit on: they are moved onto its surface by surface search. It is part "
                          "of the pattern's result.")},
       {"spacing", num("Smallest distance between two copies.", {.exmin = 0, .max = 100000})},
       {"method", enumeration("Where the searches start: poisson, seeded darts uniform in the target's box (a "
                              "Poisson-disk set); grid, the points of a staggered grid over the box at the spacing, "
                              "from its bottom up (the paper's grid of points: the seed moves none of them).",
                              {"poisson", "grid"}, "poisson")},
       {"count", num("Largest number of copies; 0: as many as fit.", {.def = 0, .min = 0, .max = 10000, .integer = true})},
       {"inset", range_with_default({0, 0}, "[low, high]: each copy is pushed into the surface by a seeded distance "
                                            "from this range, so that some sink in.")},
       {"orient", boolean("Turn each copy so that its +y is the surface normal; otherwise only move it.", true)}},
      true, {"onto", "spacing", "child"});
}

}  // namespace

std::vector<std::pair<std::string, KindSchema>> pattern_schemas() {
  return {{"ring", ring()}, {"grid", grid()}, {"phyllotaxis", phyllotaxis()}, {"scatter", scatter()}};
}

}  // namespace reef::compiler
