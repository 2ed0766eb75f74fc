// The bed's parameters, each declared once: its key, range, default and description (the
// schema fragment and the reference) and the member of bed_params.hpp's typed spec it
// fills. A bed is expanded at lowering (bed.cpp) into ordinary scene items, one per creature.
#include "bed_params.hpp"

#include "reef/compiler/schema/spec_schema.hpp"
#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler {

namespace {

using schema::Json;

SpecParams<BedVary> vary_entry() {
  using V = BedVary;
  const Json choice_item = {{"oneOf", Json::array({{{"type", "string"}, {"maxLength", 256}}, {{"type", "number"}}})}};
  return {required(bound(&V::field, "field",
                         {{"type", "string"},
                          {"pattern", "^/"},
                          {"minLength", 2},
                          {"maxLength", 256},
                          {"description", "JSON pointer into the template, e.g. /tentacles/length, /arms/count or /colour."}},
                         [](const Value& v, const std::string&) { return v.text; })),
          optional(number(&V::min, "min", "Low end of the per-instance draw (an integer field draws whole numbers).",
                          {.min = -1000000, .max = 1000000})),
          optional(number(&V::max, "max", "High end of the per-instance draw.", {.min = -1000000, .max = 1000000})),
          optional(bound(&V::choose, "choose",
                         schema::with(schema::array(choice_item, 1, 64),
                                      {{"description", "Instead of a range: each instance takes one of these values "
                                                       "(colours, names or numbers), with equal odds."}}),
                         [](const Value& v, const std::string&) {
                           std::vector<const Value*> out;
                           for (const Value& x : v.items) out.push_back(&x);
                           return out;
                         }))};
}

SpecParam<BedSpecies> vary() {
  const SpecParams<BedVary> entry = vary_entry();
  const Json items = schema::record(
      "One value of the template and how it varies per instance: {min, max} draws a number; {choose} picks one value.",
      required_of(entry), properties_of(entry));
  return bound(&BedSpecies::vary, "vary",
               {{"type", "array"},
                {"maxItems", 64},
                {"default", Json::array()},
                {"description",
                 "Per-instance values of the template, drawn from the species' own stream of Reef's seeded generator."},
                {"items", items}},
               [entry](const Value& v, const std::string& ptr) {
                 std::vector<BedVary> out(v.items.size());
                 for (std::size_t i = 0; i < v.items.size(); ++i) {
                   BedVary& e = out[i];
                   e.source = &v.items[i];
                   e.pointer = pointer_append(ptr, i);
                   read_spec_params(entry, e, e.origins, v.items[i], e.pointer);
                 }
                 return out;
               });
}

SpecParams<BedSpecies> species_params() {
  using S = BedSpecies;
  return {
      required(bound(&S::templ, "template",
                     schema::ref("node",
                                 "What each instance is: a creature (kind: stomphia_coccinea, dermasterias_imbricata, with "
                                 "its parameters) or raw nodes and patterns, in its own frame with +y up and its base at "
                                 "the bottom."),
                     [](const Value& v, const std::string&) { return &v; })),
      optional(name(&S::name, "name",
                    "The species' name in its instances' names (BED/NAME/INDEX) and in its stream of random draws; "
                    "default: the template's name, else its kind.")),
      optional(number(&S::count, "count", "How many instances (or density).", {.min = 0, .max = 1000000, .integer = true})),
      optional(number(&S::density, "density",
                      "Instances per square metre of the substrate's surface that max_slope allows (instead of count): "
                      "the count is the density times that area, rounded.",
                      {.exmin = 0, .max = 1000000})),
      bound(&S::scale, "scale", {{"$ref", "#/definitions/range"}, {"default", {1, 1}},
                                 {"description", "[low, high]: each instance's uniform scale, drawn per instance."}},
            [](const Value& v, const std::string&) { return std::array<double, 2>{v.items[0].number, v.items[1].number}; }),
      choice(&S::orient, "orient",
             "normal: each instance's +y is the substrate's outward normal where it sits; upright: its +y stays the "
             "world's +y.",
             {{"normal", BedOrient::normal}, {"upright", BedOrient::upright}}, "normal"),
      number(&S::clearance, "clearance",
             "Gap kept between this species' footprints and any other instance's (two instances keep the mean of their "
             "clearances), in the spec's units.",
             {.def = 0, .min = 0, .max = 100000}),
      number(&S::max_slope, "max_slope",
             "Steepest place an instance may sit: the largest angle, degrees, between the substrate's normal there and "
             "+y (90: not under overhangs; 180: anywhere).",
             {.def = 180, .min = 0, .max = 180}),
      number(&S::press, "press",
             "How deep each instance is pressed into the substrate, in the spec's units, along its +y: a pressed "
             "instance yields to the substrate as a soft item does to a firm one in a contact (the instance minus the "
             "substrate), so its underside follows the substrate's surface over a patch, with no gap and no "
             "interpenetration, and the substrate keeps its shape. At most half an instance's height at its centre; "
             "pressed instances share no mesh. 0: each rests its lowest point on the surface.",
             {.def = 0, .min = 0, .max = 100000}),
      number(&S::variants, "variants",
             "How many distinct shapes the instances take (their seeds and vary draws repeat), for instances that can "
             "share a mesh; 0: every instance its own.",
             {.def = 0, .min = 0, .max = 100000, .integer = true}),
      seed(&S::seed, "seed", "Seed of this species' stream, mixed with the bed's seed and the species' name.", 0),
      vary()};
}

SpecParam<BedSpec> species() {
  const SpecParams<BedSpecies> entry = species_params();
  const Json items = schema::record("One species of the bed: its template, how many, and how each instance varies.",
                                    required_of(entry), properties_of(entry));
  return required(bound(&BedSpec::species, "species",
                        schema::with(schema::array(items, 1, 16),
                                     {{"description",
                                       "The species, placed in this order: an instance keeps clear of those placed "
                                       "before it, so list the largest first."}}),
                        [entry](const Value& v, const std::string& ptr) {
                          std::vector<BedSpecies> out(v.items.size());
                          for (std::size_t i = 0; i < v.items.size(); ++i) {
                            BedSpecies& s = out[i];
                            s.source = &v.items[i];
                            s.pointer = pointer_append(ptr, i);
                            read_spec_params(entry, s, s.origins, v.items[i], s.pointer);
                          }
                          return out;
                        }));
}

const SpecParams<BedSpec>& bed_params() {
  static const SpecParams<BedSpec> p{
      required(name(&BedSpec::onto, "onto",
                    "The scene item the creatures sit on (the substrate): any item written in the scene, not a bed.")),
      seed(&BedSpec::seed, "seed", "Seed of the bed's placement, mixed with the spec's seed.", 0), species()};
  return p;
}

}  // namespace

BedSpec read_bed(const Value& v, const std::string& ptr) {
  BedSpec out;
  read_spec_params(bed_params(), out, out.origins, v, ptr);
  return out;
}

schema::Json bed_definition() {
  const char* desc =
      "A bed of creatures on another scene item's surface: expanded at lowering into ordinary scene items, one per "
      "creature, named BED/SPECIES/INDEX. Instances are placed by Poisson-disk dart throwing on the substrate's "
      "surface (each dart moved onto it by the surface search), each footprint a sphere about its own box's centre that "
      "holds its whole surface (plus clearance) and disjoint from every other, each resting its lowest point on the surface (or, with press, set into it and cut by it).";
  Json props = {{"kind", {{"const", "bed"}, {"description", desc}}},
                {"name", schema::name("Name of the bed: the first part of its instances' names.", "bed")}};
  props = schema::with(props, properties_of(bed_params()));
  std::vector<std::string> required{"kind"};
  for (std::string& k : required_of(bed_params())) required.push_back(std::move(k));
  return {{"type", "object"},
          {"description", desc},
          {"additionalProperties", false},
          {"required", required},
          {"properties", props}};
}

}  // namespace reef::compiler
