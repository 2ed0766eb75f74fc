// The anemone's parameters, each declared once: its key, range, default and description
// (the schema fragment and the reference) and the member of spec.hpp's Spec it fills.
#include "reef/compiler/lower/phyllotaxis.hpp"
#include "reef/compiler/lower/spec_params.hpp"
#include "spec.hpp"
#include "stomphia_coccinea.hpp"

namespace reef::compiler {

namespace stomphia {

namespace {

using schema::Json;

// A number in [low, high] with a default.
template <class S>
SpecParam<S> ranged(double S::*m, std::string_view key, const std::string& desc, const Json& def, const Json& low,
                    const Json& high) {
  return number(m, key, desc, {.def = def, .min = low, .max = high});
}

// A positive number up to `high` with a default.
template <class S>
SpecParam<S> positive(double S::*m, std::string_view key, const std::string& desc, const Json& def, const Json& high) {
  return number(m, key, desc, {.def = def, .exmin = 0, .max = high});
}

SpecParams<BodySpec> body() {
  return {
      bound(&BodySpec::paper, "form",
            {{"enum", {"smooth", "paper"}},
             {"default", "smooth"},
             {"description",
              "smooth: one surface of revolution (a lathe of a smooth radius profile) whose base spreads into the "
              "pedal disk and whose column widens under the oral disk, blended with the disk. paper: section 5.1's "
              "construction, a cylinder blended with a flattened torus for the base (with seeded lumps) and a torus "
              "for the disk (figure 5)."}},
            [](const Value& v, const std::string&) { return v.text == "paper"; }),
      ranged(&BodySpec::height, "height", "Height of the column from the base to the disk, cm.", 3.5, 0.5, 20),
      ranged(&BodySpec::base_radius, "base_radius", "Radius of the adherent base, cm (about 2.5: a 5 cm base).", 2.5,
             0.2, 20),
      ranged(&BodySpec::disk_radius, "disk_radius", "Radius of the upper disk, cm (about 1.5: a 3 cm disk).", 1.5, 0.2,
             20),
      ranged(&BodySpec::column_radius, "column_radius", "Radius of the column, cm; narrower than base and disk.", 1.1,
             0.1, 20),
      ranged(&BodySpec::base_irregularity, "base_irregularity",
             "Relative noise on the base outline (the paper form's lumps; the smooth form's base is round).", 0.12, 0,
             0.5),
      ranged(&BodySpec::closure, "closure",
             "How far the margin (the column's top) has closed over the crown, 0 (open) to 1 (every tentacle "
             "covered, as in a contraction); the smooth form only.",
             0, 0, 1)};
}

SpecParams<MouthSpec> mouth() {
  return {ranged(&MouthSpec::length, "length", "Length of the slit, cm.", 0.7, 0, 10),
          ranged(&MouthSpec::width, "width",
                 "Width of the slit at the disk, cm: the line primitive's cross-section, stretched downward.", 0.14,
                 0.01, 5),
          ranged(&MouthSpec::depth, "depth",
                 "Depth of the slit below the centre of the disk, cm (at least its width, so that it shows from "
                 "above).",
                 0.3, 0.01, 10)};
}

// How many tentacles, where and how big.
SpecParams<TentacleSpec> tentacle_layout() {
  return {
      bound(&TentacleSpec::emergent, "mode",
            {{"enum", {"fixed", "emergent"}},
             {"default", "fixed"},
             {"description",
              "fixed: each cycle holds the count in 'cycles'. emergent: the collision-based phyllotaxis fills rings "
              "from the margin inward until no more tentacles fit on them (the counts then follow from the disk, the "
              "tentacle sizes and 'spacing'; 'cycles' is ignored, and the report lists the counts)."}},
            [](const Value& v, const std::string&) { return v.text == "emergent"; }),
      paper("5.1: four cycles, 6, 12, 18, 36 = 72 or 6, 10, 16, 32 = 64, the innermost first",
            bound(&TentacleSpec::cycles, "cycles",
                  schema::with(
                      schema::array({{"type", "integer"}, {"minimum", 1}, {"maximum", 200}}, 1, 8),
                      {{"default", {6, 12, 18, 36}},
                       {"description", "Tentacles per cycle, innermost first (6, 12, 18, 36 = 72; 6, 10, 16, 32 = 64)."}}),
                  [](const Value& v, const std::string&) {
                    std::vector<int> out;
                    // .number, not .integer: the schema's integers include 6.0, whose .integer is 0.
                    for (const Value& c : v.items) out.push_back(static_cast<int>(c.number));
                    return out;
                  })),
      paper("2.3 and 5.1, The Tentacles: successive tentacles 137.5 degrees apart",
            bound(&TentacleSpec::divergence, "divergence_angle",
                  schema::divergence_angle("Angle between successive tentacles, degrees; 'golden' is the exact 137.50776..."),
                  [](const Value& v, const std::string&) {
                    return v.type == Value::Type::string ? kGoldenAngleDegrees : v.number;
                  })),
      positive(&TentacleSpec::length, "length", "Length of the outermost cycle's tentacles, cm.", 1.1, 10),
      positive(&TentacleSpec::inner_length, "inner_length",
               "Length of the innermost cycle's tentacles, cm (the paper: up to 1.5).", 1.4, 10),
      positive(&TentacleSpec::base_radius, "base_radius", "Surface radius at a tentacle's base, cm.", 0.1, 2),
      positive(&TentacleSpec::tip_radius, "tip_radius", "Surface radius at a tentacle's tip, cm.", 0.035, 2),
      ranged(&TentacleSpec::tip_fraction, "tip_fraction", "Fraction of the length taken by the tip, the second layer.",
             0.3, 0.05, 0.9),
      ranged(&TentacleSpec::irregularity, "irregularity",
             "Relative coherent noise on length and tip radius; outer cycles get more.", 0.12, 0, 0.5),
      ranged(&TentacleSpec::spacing, "spacing",
             "Two tentacle bases keep at least this many times the sum of their radii apart, so neighbours "
             "stand apart instead of touching.",
             1.3, 1, 4),
      ranged(&TentacleSpec::blend, "blend",
             "Width of a tentacle's field, in base radii: how far beyond its surface it blends with the disk "
             "(the fillet at its base); the Wyvill kernel's own is 2.2.",
             1.4, 1.05, 4),
      ranged(&TentacleSpec::upright, "upright",
             "How far an outer tentacle's axis leans from the surface normal (0, the paper's choice) towards "
             "the disk's axis (1) where it leaves the body: the disk is dished, and its normals lean inward. "
             "The middle cycles rise upright (along this axis only where upright ones would meet), the inner "
             "cycle leans outward under its hook over the disk.",
             0.5, 0, 1),
      ranged(&TentacleSpec::clear_radius, "clear_radius",
             "Radius of the tentacle-free centre of the disk around the mouth, cm: no tip comes nearer "
             "the axis, and no base nearer than one base radius more.",
             0.4, 0, 20),
      ranged(&TentacleSpec::clearance, "clearance",
             "Least gap between two tentacles anywhere along them, cm; a bend that would bring a tentacle "
             "nearer another, or onto the body, is reduced.",
             0.06, 0, 2),
      ranged(
          &TentacleSpec::position_irregularity, "position_irregularity",
          "Largest offset of a base from its phyllotactic place, in base radii, for the outer cycle (coherent noise; "
          "the inner cycle gets a quarter, the cycles between in proportion).",
          0.6, 0, 3),
      positive(&TentacleSpec::noise_scale, "noise_scale",
               "Feature size of the coherent noise over the crown, cm: neighbours closer than this vary "
               "together.",
               0.7, 100)};
}

// How the tentacles bend.
SpecParams<TentacleSpec> tentacle_bends() {
  return {
      ranged(&TentacleSpec::margin_bend, "margin_bend",
             "Bend of the outer cycle down over the margin, degrees.", 120, 0, 180),
      ranged(&TentacleSpec::inner_bend, "inner_bend",
             "Bend of the innermost cycle inward over the disk, degrees, high on the tentacle (a hook); "
             "reduced where a tip would enter the tentacle-free centre.",
             70, 0, 180),
      ranged(&TentacleSpec::random_bend, "random_bend",
             "Mean bend of the middle cycles, degrees, in directions set by the noise: inward and outward "
             "alike.", 40, 0, 180),
      ranged(&TentacleSpec::bend_variation, "bend_variation",
             "Largest noise offset of a tentacle's bend angle, degrees (half of it for the inner cycle).", 25, 0, 90),
      ranged(&TentacleSpec::centre_variation, "centre_variation",
             "Largest noise offset of a tentacle's bend centre, as a fraction of its length.", 0.12, 0, 0.5),
      ranged(&TentacleSpec::range_variation, "range_variation",
             "Largest noise offset of a tentacle's bend range, as a fraction of its length.", 0.15, 0, 0.5),
      ranged(&TentacleSpec::orientation_variation, "orientation_variation",
             "Largest noise turn of the outer and inner cycles' bending direction about the normal, degrees (the "
             "middle cycles turn every way).",
             25, 0, 180)};
}

SpecParams<TentacleSpec> tentacles() {
  SpecParams<TentacleSpec> all = tentacle_layout();
  for (SpecParam<TentacleSpec>& p : tentacle_bends())
    all.push_back(paper("5.1, Anemone Deformations: the bending angle, centre, range and orientation, set by noise", std::move(p)));
  return all;
}

SpecParams<GlobalBendSpec> bend() {
  return {ranged(&GlobalBendSpec::angle, "angle",
                 "Bend angle of the curl over the column, degrees (0: upright). Figure 8's 270 degrees: a curl of "
                 "180 and a turn of 90; a curl of 270 in one plane ends back at its own column.",
                 0, -270, 270),
          ranged(&GlobalBendSpec::radius, "radius",
                 "Radius of curvature of the bent column, cm; 0: the tightest curl that never folds it (1.4 "
                 "column radii). A wider curl holds the crown clear of the column.",
                 0, 0, 1000),
          ranged(&GlobalBendSpec::turn, "turn",
                 "Bend of the top of the column aside (towards +x), degrees, between the curl and the crown: after "
                 "a curl of 180 degrees a turn of 90 has the crown look sideways, clear of the column.",
                 0, -180, 180)};
}

SpecParams<Palette> colours() {
  return {colour(&Palette::column, "column", "Column: pale orange.", "#f5c9a6"),
          colour(&Palette::column_patch, "column_patch", "Irregular patches on the column.", "#e5662e"),
          colour(&Palette::disk, "disk", "Upper disk: translucent pale.", "#f2ddc8"),
          colour(&Palette::disk_patch, "disk_patch", "Patches on the disk.", "#ea7a3a"),
          colour(&Palette::tentacle, "tentacle",
                 "Tentacles: transparent, tinged pale salmon (a translucent tentacle reads darker than the white "
                 "spot at its base).",
                 "#eebd9f"),
          colour(&Palette::ring, "ring", "The two rings around each tentacle.", "#e4572e"),
          colour(&Palette::spot, "spot",
                 "The small white spot at each tentacle's base, which stands out against the tentacle.", "#ffffff"),
          colour(&Palette::mouth, "mouth", "Inside of the mouth slit.", "#b8482a")};
}

SpecParams<Spec> spec_params() {
  return {seed(&Spec::seed, "seed", "Seed of this creature's noise, mixed with the spec's seed.", 0),
          paper("5.1, The Main Body (figure 5, left); components 1 to 3 of section 3.1",
                group(&Spec::body, "body", "The column, base and upper disk.", body())),
          paper("5.1, The Main Body: a line primitive subtracted from the body (figure 5, right)",
                group(&Spec::mouth, "mouth", "The slit mouth in the tentacle-free centre of the disk.", mouth())),
          paper("5.1, The Tentacles (figures 6 and 7), after the phyllotaxis of section 2.3; component 4 of section 3.1",
                group(&Spec::tentacles, "tentacles",
                      "Tentacles placed by the modified collision-based phyllotaxis of section 5.1.", tentacles())),
          paper("5.1, Anemone Deformations: the global deformation of the body (figure 8)",
                group(&Spec::bend, "bend", "A global bend of the whole anemone (figure 8), above the tentacles.", bend())),
          paper("3.1, the colours of the column, disk and tentacles",
                group(&Spec::colours, "colours", "The palette of section 3.1.", colours()))};
}

}  // namespace

Spec read_spec(const Value& spec, const std::string& ptr) {
  Spec s;
  static const SpecParams<Spec> params = spec_params();  // built once: their schema fragments are not free
  read_spec_params(params, s, s.origins, spec, ptr);
  return s;
}

}  // namespace stomphia

KindSchema stomphia_schema() {
  return {
      "The sea anemone Stomphia coccinea (paper, sections 3.1 and 5.1).", properties_of(stomphia::spec_params()), {}};
}

}  // namespace reef::compiler
