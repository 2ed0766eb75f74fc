#pragma once
// The leather star's parameters as typed values, read once from the schema-filled spec
// through the parameters params.cpp declares, and the checks that must hold before
// anything is built.
#include <cstdint>
#include <string>
#include <vector>

#include "reef/attr/colour.hpp"
#include "reef/compiler/lower/context.hpp"
#include "reef/compiler/lower/spec_params.hpp"

namespace reef {
class Pcg32;
}

namespace reef::compiler::dermasterias {

// A number or a {min, max} range: a range draws one value per draw.
struct Varying {
  const Value* source = nullptr;  // where the spec says it, for diagnostics
  std::string pointer;
  bool range = false;
  double value = 0, lo = 0, hi = 0;  // value: a plain number; lo, hi: the range (or value, value)
  // Draws even for plain numbers, so adding a range to one parameter leaves the others' draws alone.
  double draw(Pcg32& rng) const;
};

enum class BumpLayout { grid, centre, none };

struct Spec {
  std::uint64_t seed = 0;
  struct Arms {
    int count = 0;
    Varying length, base_radius, tip_radius, flatten, tip_lift, bend, webbing;
    std::vector<double> lengths, angles;  // empty: every arm draws `length`, the arms are regular
  } arms;
  struct Disk {
    Varying radius, height;
    struct Madreporite {
      double radius = 0, offset = 0;
    } madreporite;
  } disk;
  struct Bumps {
    BumpLayout layout = BumpLayout::grid;
    Varying density, radius, inset;
    int count = 0;
  } bumps;
  struct Colours {
    Colour skin, blotch, outline, oral, madreporite;
    std::vector<Colour> palette;  // never empty: the blotch colour when the spec gives none
  } colours;
  Origins origins;  // where each member was written
};

// Where the parameter that fills `member` of `s` was written, for its diagnostics and the
// nodes it builds.
template <class T>
const Origins::Written& origin(const Spec& s, const T& member) {
  return s.origins.of(s, member);
}

// Reads every parameter (params.cpp); the validator has filled each default, so a missing key is a bug.
Spec read_spec(const Value& spec, const std::string& ptr);

// Reports every semantic error of the spec; true when there is none.
bool check_spec(LowerContext& cx, const Spec& s);

}  // namespace reef::compiler::dermasterias
