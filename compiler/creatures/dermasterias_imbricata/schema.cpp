// The leather star's schema: every key spec.cpp reads, with its range and the default the
// validator fills in (the only defaults).
#include "dermasterias.hpp"
#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler {

namespace {

using namespace schema;

// Per-arm values, cm or degrees: when given, one per arm.
Json per_arm(const Json& low, const Json& high, const std::string& desc) {
  return with(array({{"type", "number"}, {"minimum", low}, {"maximum", high}}, 0, 12),
              {{"default", Json::array()}, {"description", desc}});
}

Json arms() {
  return obj(
      "The arms: cone primitives in the X-Z plane on a circle.",
      {{"count", num("Number of arms (usually 5).", {.def = 5, .min = 3, .max = 12, .integer = true})},
       {"length", varnum("Length of an arm from the centre to its tip, cm (up to 12). A range draws once per arm, as do "
                         "base_radius, tip_radius, tip_lift and bend.",
                         10, 2, 30)},
       {"lengths", per_arm(2, 30, "Per-arm lengths, cm; when given, one per arm, overriding length.")},
       {"angles", per_arm(-360, 360,
                          "Per-arm angles in degrees, as measured from a picture; when given, one per arm. Regular by "
                          "default.")},
       {"base_radius", varnum("Surface radius of an arm where it leaves the disk, cm.", 2.3, 0.3, 8)},
       {"tip_radius", varnum("Surface radius at an arm's tip, cm.", 0.8, 0.1, 4)},
       {"flatten", varnum("Height of an arm's cross-section above the substrate over its width: the arm is a dome on a "
                          "flat oral side.",
                          0.4, 0.15, 1)},
       {"tip_lift",
        varnum("How far the tips turn upward off the substrate, degrees, over the outer 45% of the arm.", 35, 0, 80)},
       {"bend", varnum("Sideways bend of each leg, degrees (figure 13: slightly bent).", 0, -60, 60)},
       {"webbing", varnum("Webbing between the arms, 0 (none) to 1.", 0.35, 0, 1)}});
}

Json disk() {
  const Json madreporite = obj(
      "The madreporite: a small light button on the disk's upper side, off centre between the first two arms.",
      {{"radius", num("Surface radius of the button, cm; 0 leaves it out.", {.def = 0.4, .min = 0, .max = 3})},
       {"offset", num("Its distance from the centre, as a fraction of the disk radius.", {.def = 0.45, .min = 0, .max = 0.9})}});
  return obj("The large, high central disk.",
             {{"radius", varnum("Radius of the disk, cm.", 4.0, 1, 15)},
              {"height", varnum("Height of the disk's dome above the substrate, cm (the disk is about a third as high "
                                "as it is wide).",
                                3.0, 0.5, 10)},
              {"madreporite", madreporite}});
}

Json bumps() {
  return obj(
      "Point primitives over the skin (figure 12), or a few at the centre (figure 13).",
      {{"layout", enumeration("grid: a grid over every arm; centre: a few at random angles and radii near the centre; "
                              "none.",
                              {"grid", "centre", "none"}, "grid")},
       {"density", varnum("Bumps per square cm of arm surface (grid layout).", 2.5, 0.05, 8)},
       {"count", num("Number of bumps (centre layout).", {.def = 14, .min = 0, .max = 500, .integer = true})},
       {"radius", varnum("Surface radius of a bump, cm.", 0.3, 0.05, 2)},
       {"inset", varnum("Largest random push into the surface, as a fraction of the bump radius; beyond 1 a bump "
                        "disappears.",
                        1.3, 0, 3)}});
}

Json colours() {
  const Json browns = {"#5b3a29", "#7a4a2e", "#8e5a3c", "#a0663f", "#6b4226", "#b07850"};
  return obj(
      "Mottled reddish-brown to orange skin with grey-rimmed blotches; bumps from a palette of browns.",
      {{"skin", colour("Base colour of the skin: orange.", "#c96a34")},
       {"blotch", colour("Reddish-brown blotches.", "#8a3b22")},
       {"outline", colour("The grey rim of each blotch.", "#8e9399")},
       {"oral", colour("The oral side, flat on the substrate.", "#d99a62")},
       {"madreporite", colour("The madreporite's light button.", "#eadcb8")},
       {"palette", with(array({{"$ref", "#/definitions/colour"}}, 1, 32),
                        {{"default", browns},
                         {"description", "Colours a bump is drawn from (the paper: six browns found on the star)."}})}});
}

}  // namespace

KindSchema dermasterias_schema() {
  return KindSchema{"The leather star Dermasterias imbricata (paper, sections 3.2 and 5.2).",
                    {{"seed", seed("Seed of this creature's randomness, mixed with the spec's seed: one spec and a list "
                                   "of seeds give a family of stars.",
                                   0)},
                     {"arms", arms()},
                     {"disk", disk()},
                     {"bumps", bumps()},
                     {"colours", colours()}},
                    {}};
}

}  // namespace reef::compiler
