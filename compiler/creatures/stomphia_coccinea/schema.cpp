// The anemone's schema: every key spec.cpp reads, with its range and the default the
// validator fills in (the only defaults).
#include "reef/compiler/schema/vocabulary.hpp"
#include "stomphia_coccinea.hpp"

namespace reef::compiler {

namespace {

using namespace schema;

// A number in [low, high] with a default.
Json ranged(const std::string& desc, const Json& def, const Json& low, const Json& high) {
  return num(desc, {.def = def, .min = low, .max = high});
}

// A positive number up to `high` with a default.
Json positive(const std::string& desc, const Json& def, const Json& high) {
  return num(desc, {.def = def, .exmin = 0, .max = high});
}

Json body() {
  return obj("The column, base and upper disk.",
             {{"height", ranged("Height of the column from the base to the disk, cm.", 3.5, 0.5, 20)},
              {"base_radius", ranged("Radius of the adherent base, cm (about 2.5: a 5 cm base).", 2.5, 0.2, 20)},
              {"disk_radius", ranged("Radius of the upper disk, cm (about 1.5: a 3 cm disk).", 1.5, 0.2, 20)},
              {"column_radius", ranged("Radius of the column, cm; narrower than base and disk.", 1.1, 0.1, 20)},
              {"base_irregularity", ranged("Relative noise on the base outline.", 0.12, 0, 0.5)}});
}

Json mouth() {
  return obj(
      "The slit mouth in the tentacle-free centre of the disk.",
      {{"length", ranged("Length of the slit, cm.", 0.7, 0, 10)},
       {"width", ranged("Width of the slit at the disk, cm: the line primitive's cross-section, stretched downward.", 0.14,
                        0.01, 5)},
       {"depth", ranged("Depth of the slit below the centre of the disk, cm (at least its width, so that it shows from "
                        "above).",
                        0.3, 0.01, 10)}});
}

// How many tentacles, where and how big.
Json tentacle_layout() {
  return {
      {"mode", {{"enum", {"fixed", "emergent"}},
                {"default", "fixed"},
                {"description",
                 "fixed: each cycle holds the count in 'cycles'. emergent: the collision-based phyllotaxis fills rings "
                 "from the margin inward until no more tentacles fit on them (the counts then follow from the disk, the "
                 "tentacle sizes and 'spacing'; 'cycles' is ignored, and the report lists the counts)."}}},
      {"cycles", with(array({{"type", "integer"}, {"minimum", 1}, {"maximum", 200}}, 1, 8),
                      {{"default", {6, 12, 18, 36}},
                       {"description", "Tentacles per cycle, innermost first (6, 12, 18, 36 = 72; 6, 10, 16, 32 = 64)."}})},
      {"divergence_angle",
       divergence_angle("Angle between successive tentacles, degrees; 'golden' is the exact 137.50776...")},
      {"length", positive("Length of the outermost cycle's tentacles, cm.", 1.1, 10)},
      {"inner_length", positive("Length of the innermost cycle's tentacles, cm (the paper: up to 1.5).", 1.4, 10)},
      {"base_radius", positive("Surface radius at a tentacle's base, cm.", 0.1, 2)},
      {"tip_radius", positive("Surface radius at a tentacle's tip, cm.", 0.035, 2)},
      {"tip_fraction", ranged("Fraction of the length taken by the tip, the second layer.", 0.3, 0.05, 0.9)},
      {"irregularity", ranged("Relative coherent noise on length and tip radius; outer cycles get more.", 0.12, 0, 0.5)},
      {"spacing", ranged("Two tentacle bases keep at least this many times the sum of their radii apart, so neighbours "
                         "stand apart instead of touching.",
                         1.3, 1, 4)},
      {"blend", ranged("Width of a tentacle's field, in base radii: how far beyond its surface it blends with the disk "
                       "(the fillet at its base); the Wyvill kernel's own is 2.2.",
                       1.4, 1.05, 4)},
      {"upright", ranged("How far a tentacle's axis leans from the surface normal (0, the paper's choice) towards the "
                         "disk's axis (1) where it leaves the body: the disk is dished, and its normals lean inward.",
                         0.5, 0, 1)},
      {"clear_radius", ranged("Radius of the tentacle-free centre of the disk around the mouth, cm: no tip comes nearer "
                              "the axis, and no base nearer than one base radius more.",
                              0.4, 0, 20)},
      {"clearance", ranged("Least gap between two tentacles anywhere along them, cm; a bend that would bring a tentacle "
                           "nearer another, or onto the body, is reduced.",
                           0.06, 0, 2)},
      {"position_irregularity",
       ranged("Largest offset of a base from its phyllotactic place, in base radii, for the outer cycle (coherent noise; "
              "the inner cycle gets a quarter, the cycles between in proportion).",
              0.6, 0, 3)},
      {"noise_scale", positive("Feature size of the coherent noise over the crown, cm: neighbours closer than this vary "
                               "together.",
                               0.7, 100)}};
}

// How the tentacles bend.
Json tentacle_bends() {
  return {
      {"margin_bend",
       ranged("Bend of the outer cycle down over the margin, degrees (the next cycle in bends 55% of it).", 120, 0, 180)},
      {"inner_bend", ranged("Bend of the innermost cycle inward over the disk, degrees; reduced where a tip would enter "
                            "the tentacle-free centre.",
                            70, 0, 180)},
      {"random_bend", ranged("Mean bend of the middle cycles, degrees, in directions set by the noise.", 30, 0, 180)},
      {"bend_variation",
       ranged("Largest noise offset of a tentacle's bend angle, degrees (half of it for the inner cycle).", 25, 0, 90)},
      {"centre_variation",
       ranged("Largest noise offset of a tentacle's bend centre, as a fraction of its length.", 0.12, 0, 0.5)},
      {"range_variation",
       ranged("Largest noise offset of a tentacle's bend range, as a fraction of its length.", 0.15, 0, 0.5)},
      {"orientation_variation",
       ranged("Largest noise turn of the outer and inner cycles' bending direction about the normal, degrees (the "
              "middle cycles turn every way).",
              25, 0, 180)}};
}

Json tentacles() {
  return obj("Tentacles placed by the modified collision-based phyllotaxis of section 5.1.",
             with(tentacle_layout(), tentacle_bends()));
}

Json bend() {
  return obj(
      "A global bend of the whole anemone (figure 8), above the tentacles.",
      {{"angle", ranged("Bend angle of the curl over the column, degrees (0: upright). Figure 8's 270 degrees: a curl of "
                        "180 and a turn of 90; a curl of 270 in one plane ends back at its own column.",
                        0, -270, 270)},
       {"radius", ranged("Radius of curvature of the bent column, cm; 0: the tightest curl that never folds it (1.4 "
                         "column radii). A wider curl holds the crown clear of the column.",
                         0, 0, 1000)},
       {"turn", ranged("Bend of the top of the column aside (towards +x), degrees, between the curl and the crown: after "
                       "a curl of 180 degrees a turn of 90 has the crown look sideways, clear of the column.",
                       0, -180, 180)}});
}

Json colours() {
  return obj(
      "The palette of section 3.1.",
      {{"column", colour("Column: pale orange.", "#f5c9a6")},
       {"column_patch", colour("Irregular patches on the column.", "#e5662e")},
       {"disk", colour("Upper disk: translucent pale.", "#f2ddc8")},
       {"disk_patch", colour("Patches on the disk.", "#ea7a3a")},
       {"tentacle", colour("Tentacles: white or transparent (a translucent tentacle reads darker than the white spot at "
                           "its base).",
                           "#e8d6c6")},
       {"ring", colour("The two rings around each tentacle.", "#e4572e")},
       {"spot", colour("The small white spot at each tentacle's base, which stands out against the tentacle.", "#ffffff")},
       {"mouth", colour("Inside of the mouth slit.", "#b8482a")}});
}

}  // namespace

KindSchema stomphia_schema() {
  return KindSchema{"The sea anemone Stomphia coccinea (paper, sections 3.1 and 5.1).",
                    {{"seed", seed("Seed of this creature's noise, mixed with the spec's seed.", 0)},
                     {"body", body()},
                     {"mouth", mouth()},
                     {"tentacles", tentacles()},
                     {"bend", bend()},
                     {"colours", colours()}},
                    {}};
}

}  // namespace reef::compiler
