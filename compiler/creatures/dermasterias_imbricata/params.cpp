// The leather star's parameters, each declared once: its key, range, default and
// description (the schema fragment and the reference) and the member of spec.hpp's Spec
// it fills.
#include "dermasterias.hpp"
#include "reef/compiler/lower/spec_params.hpp"
#include "spec.hpp"

namespace reef::compiler {

namespace dermasterias {

namespace {

using schema::Json;

// A number, or {min, max} for a draw per arm (or per bump).
template <class S>
SpecParam<S> varying(Varying S::*m, std::string_view key, const std::string& desc, const Json& def, const Json& low,
                     const Json& high) {
  return bound(m, key, schema::varnum(desc, def, low, high), [](const Value& v, const std::string& ptr) {
    Varying out;
    out.source = &v;
    out.pointer = ptr;
    if (v.type == Value::Type::mapping) {
      out.range = true;
      out.lo = number(v, "min");
      out.hi = number(v, "max");
    } else {
      out.value = out.lo = out.hi = v.number;
    }
    return out;
  });
}

// Per-arm values, cm or degrees: when given, one per arm.
SpecParam<Spec::Arms> per_arm(std::vector<double> Spec::Arms::*m, std::string_view key, const Json& low,
                              const Json& high, const std::string& desc) {
  return bound(m, key,
               schema::with(schema::array({{"type", "number"}, {"minimum", low}, {"maximum", high}}, 0, 12),
                            {{"default", Json::array()}, {"description", desc}}),
               [](const Value& v, const std::string&) {
                 std::vector<double> out;
                 for (const Value& x : v.items) out.push_back(x.number);
                 return out;
               });
}

SpecParams<Spec::Arms> arms() {
  return {
      number(&Spec::Arms::count, "count", "Number of arms (usually 5).",
             {.def = 5, .min = 3, .max = 12, .integer = true}),
      varying(&Spec::Arms::length, "length",
              "Length of an arm from the centre to its tip, cm (up to 12). A range draws once per arm, as do "
              "base_radius, tip_radius, tip_lift and bend.",
              10, 2, 30),
      per_arm(&Spec::Arms::lengths, "lengths", 2, 30,
              "Per-arm lengths, cm; when given, one per arm, overriding length."),
      per_arm(&Spec::Arms::angles, "angles", -360, 360,
              "Per-arm angles in degrees, as measured from a picture; when given, one per arm. Regular by default."),
      varying(&Spec::Arms::base_radius, "base_radius", "Surface radius of an arm where it leaves the disk, cm.", 2.3,
              0.3, 8),
      varying(&Spec::Arms::tip_radius, "tip_radius", "Surface radius at an arm's tip, cm.", 0.8, 0.1, 4),
      varying(
          &Spec::Arms::flatten, "flatten",
          "Height of an arm's cross-section above the substrate over its width: the arm is a dome on a flat oral side.",
          0.4, 0.15, 1),
      varying(&Spec::Arms::tip_lift, "tip_lift",
              "How far the tips turn upward off the substrate, degrees, over the outer 45% of the arm.", 35, 0, 80),
      paper("5.2, the second leather star, its legs slightly bent (figure 13)",
            varying(&Spec::Arms::bend, "bend", "Sideways bend of each leg, degrees (figure 13: slightly bent).", 0, -60, 60)),
      varying(&Spec::Arms::webbing, "webbing", "Webbing between the arms, 0 (none) to 1.", 0.35, 0, 1)};
}

SpecParams<Spec::Disk::Madreporite> madreporite() {
  using M = Spec::Disk::Madreporite;
  return {number(&M::radius, "radius", "Surface radius of the button, cm; 0 leaves it out.",
                 {.def = 0.4, .min = 0, .max = 3}),
          number(&M::offset, "offset", "Its distance from the centre, as a fraction of the disk radius.",
                 {.def = 0.45, .min = 0, .max = 0.9})};
}

SpecParams<Spec::Disk> disk() {
  return {
      varying(&Spec::Disk::radius, "radius", "Radius of the disk, cm.", 4.0, 1, 15),
      varying(&Spec::Disk::height, "height",
              "Height of the disk's dome above the substrate, cm (the disk is about a third as high as it is wide).",
              3.0, 0.5, 10),
      group(&Spec::Disk::madreporite, "madreporite",
            "The madreporite: a small light button on the disk's upper side, off centre between the first two arms.",
            madreporite())};
}

SpecParams<Spec::Bumps> bumps() {
  using B = Spec::Bumps;
  return {choice(&B::layout, "layout",
                 "grid: a grid over every arm; centre: a few at random angles and radii near the centre; none.",
                 {{"grid", BumpLayout::grid}, {"centre", BumpLayout::centre}, {"none", BumpLayout::none}}, "grid"),
          varying(&B::density, "density", "Bumps per square cm of arm surface (grid layout).", 2.5, 0.05, 8),
          number(&B::count, "count", "Number of bumps (centre layout).",
                 {.def = 14, .min = 0, .max = 500, .integer = true}),
          varying(&B::radius, "radius", "Surface radius of a bump, cm.", 0.3, 0.05, 2),
          varying(&B::inset, "inset",
                  "Largest random push into the surface, as a fraction of the bump radius; beyond 1 a bump disappears.",
                  1.3, 0, 3)};
}

// Colours a bump is drawn from.
SpecParam<Spec::Colours> palette() {
  const Json browns = {"#5b3a29", "#7a4a2e", "#8e5a3c", "#a0663f", "#6b4226", "#b07850"};
  return bound(
      &Spec::Colours::palette, "palette",
      schema::with(schema::array({{"$ref", "#/definitions/colour"}}, 1, 32),
                   {{"default", browns},
                    {"description", "Colours a bump is drawn from (the paper: six browns found on the star)."}}),
      [](const Value& v, const std::string&) {
        std::vector<Colour> out;
        for (const Value& c : v.items)
          if (auto col = colour_from_hex(c.text)) out.push_back(*col);
        return out;
      });
}

SpecParams<Spec::Colours> colours() {
  using C = Spec::Colours;
  return {colour(&C::skin, "skin", "Base colour of the skin: orange.", "#c96a34"),
          colour(&C::blotch, "blotch", "Reddish-brown blotches.", "#8a3b22"),
          colour(&C::outline, "outline", "The grey rim of each blotch.", "#8e9399"),
          colour(&C::oral, "oral", "The oral side, flat on the substrate.", "#d99a62"),
          colour(&C::madreporite, "madreporite", "The madreporite's light button.", "#eadcb8"),
          palette()};
}

SpecParams<Spec> spec_params() {
  return {seed(&Spec::seed, "seed",
               "Seed of this creature's randomness, mixed with the spec's seed: one spec and a list of seeds give a "
               "family of stars.",
               0),
          paper("5.2, steps 1 and 2: five cones rotated into the X-Z plane on a circle (figure 11, left)",
                group(&Spec::arms, "arms", "The arms: cone primitives in the X-Z plane on a circle.", arms())),
          paper("3.2, a large, high disk at the centre of the body",
                group(&Spec::disk, "disk", "The large, high central disk.", disk())),
          paper("5.2, step 4: point primitives moved onto the cones by surface search, some pushed in (figures 12 and 13)",
                group(&Spec::bumps, "bumps",
                      "Point primitives over the skin (figure 12), or a few at the centre (figure 13).", bumps())),
          paper("3.2, the mottled skin; 5.2, step 5: the bumps' six browns (figure 12)",
                group(&Spec::colours, "colours",
                      "Mottled reddish-brown to orange skin with grey-rimmed blotches; bumps from a palette of browns.",
                      colours()))};
}

}  // namespace

Spec read_spec(const Value& spec, const std::string& ptr) {
  Spec s;
  static const SpecParams<Spec> params = spec_params();  // built once: their schema fragments are not free
  read_spec_params(params, s, s.origins, spec, ptr);
  if (s.colours.palette.empty()) s.colours.palette.push_back(s.colours.blotch);
  return s;
}

}  // namespace dermasterias

KindSchema dermasterias_schema() {
  return {"The leather star Dermasterias imbricata (paper, sections 3.2 and 5.2).",
          properties_of(dermasterias::spec_params()),
          {}};
}

}  // namespace reef::compiler
