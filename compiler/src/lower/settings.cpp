#include "reef/compiler/lower/settings.hpp"

namespace reef::compiler {

namespace {

using schema::Json;

// The box every surface must lie in, read whole: its corners are required, not defaulted.
SpecParam<MeshSettings> bounds() {
  return optional(bound(&MeshSettings::bounds, "bounds",
                        schema::record("The box every scene item's surface must lie in, in the spec's units; a surface "
                                       "reaching outside it is an error.",
                                       {"min", "max"},
                                       {{"min", schema::vec3("The box's lowest corner.")},
                                        {"max", schema::vec3("The box's highest corner.")}}),
                        [](const Value& b, const std::string&) {
                          return std::optional<Box>(Box{vector3(b, "min"), vector3(b, "max")});
                        }));
}

SpecParams<MeshSettings> mesh() {
  using M = MeshSettings;
  return {
      choice(&M::quality, "quality", "Preset: draft, preview or final.",
             {{"draft", QualityPreset::draft}, {"preview", QualityPreset::preview}, {"final", QualityPreset::final}},
             "preview"),
      optional(number(&M::surface_error, "surface_error",
                      "Largest facet distance from the surface, as a fraction of the model's bounding-box diagonal; "
                      "overrides the preset.",
                      {.min = 0.00005, .max = 0.05})),
      optional(number(&M::facet_size, "facet_size",
                      "Largest triangle circumradius, as a fraction of the diagonal; overrides the preset.",
                      {.min = 0.001, .max = 0.5})),
      optional(number(&M::facet_angle, "facet_angle", "Smallest triangle angle, degrees; overrides the preset.",
                      {.min = 5, .max = 30})),
      number(&M::max_triangles, "max_triangles", "Triangle budget per scene item; a larger mesh is an error.",
             {.def = 5000000, .min = 100, .max = 50000000, .integer = true}),
      bounds()};
}

SpecParams<OutputSettings> output() {
  return {flag(&OutputSettings::transmission, "transmission", "Add KHR_materials_transmission, for translucent tissue.",
               false),
          number(&OutputSettings::roughness, "roughness", "PBR roughness of the wet skin.",
                 {.def = 0.45, .min = 0, .max = 1})};
}

SpecParams<Settings> settings() {
  return {choice(&Settings::units, "units", "Length unit of every size in the spec; the glTF is always in metres.",
                 {{"mm", "mm"}, {"cm", "cm"}, {"m", "m"}}, "cm"),
          seed(&Settings::seed, "seed", "Seed of all noise and randomness: the same seed gives the same model.", 1),
          group(&Settings::mesh, "mesh", "How finely to mesh.", mesh()),
          group(&Settings::output, "output", "What the glTF holds.", output())};
}

SpecParams<Material> material() {
  return {name(&Material::name, "name", "Name of the glTF material."),
          number(&Material::transmission, "transmission",
                 "Fraction of light that passes through the surface: 0 opaque, 1 clear as glass "
                 "(KHR_materials_transmission).",
                 {.def = 0, .min = 0, .max = 1}),
          number(&Material::thickness, "thickness",
                 "Thickness of the part's volume, in the spec's units (KHR_materials_volume): about a tentacle's "
                 "diameter; 0 a thin wall.",
                 {.def = 0, .min = 0, .max = 1000}),
          number(&Material::ior, "ior", "Index of refraction (KHR_materials_ior); soft tissue is about 1.37.",
                 {.def = 1.5, .min = 1, .max = 3}),
          optional(number(&Material::roughness, "roughness",
                          "PBR roughness of the part; unset: the output's roughness.", {.min = 0, .max = 1})),
          optional(colour(&Material::attenuation_colour, "attenuation_colour",
                          "The colour white light turns to after attenuation_distance inside the volume.", nullptr)),
          optional(number(&Material::attenuation_distance, "attenuation_distance",
                          "Distance inside the volume, in the spec's units, after which light has the attenuation "
                          "colour; unset: no attenuation.",
                          {.exmin = 0, .max = 1000000}))};
}

// A box must have room on every axis; its max is where the spec went wrong.
void check_bounds(Settings& s, Diagnostics& diagnostics) {
  const std::optional<Box>& box = s.mesh.bounds;
  if (!box || (box->lo.x < box->hi.x && box->lo.y < box->hi.y && box->lo.z < box->hi.z)) return;
  const Origins::Written& at = s.origins.of(s, s.mesh.bounds);
  diagnostics.error(DiagnosticCode::semantic, member(*at.value, "max").position, pointer_append(at.pointer, "max"),
                    "the bounds' max must exceed their min on every axis");
  s.mesh.bounds.reset();
}

}  // namespace

Settings read_settings(const Value& spec, Diagnostics& diagnostics) {
  Settings s;
  static const SpecParams<Settings> params = settings();  // built once: their schema fragments are not free
  read_spec_params(params, s, s.origins, spec, "");
  check_bounds(s, diagnostics);
  return s;
}

Material read_material(const Value& m) {
  Material out;
  Origins unused;
  static const SpecParams<Material> params = material();
  read_spec_params(params, out, unused, m, "");
  return out;
}

Json settings_properties() { return properties_of(settings()); }
Json material_properties() { return properties_of(material()); }

}  // namespace reef::compiler
