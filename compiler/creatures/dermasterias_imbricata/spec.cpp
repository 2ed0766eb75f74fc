#include "spec.hpp"

#include <algorithm>
#include <stdexcept>

#include "reef/attr/random.hpp"
#include "reef/compiler/lower/access.hpp"

namespace reef::compiler::dermasterias {

namespace {

void semantic(LowerContext& cx, const Value& where, const std::string& pointer, const std::string& message) {
  cx.diagnostics.error(DiagnosticCode::semantic, where.position, pointer, message).token = where.is_written_scalar();
}

void check_range(LowerContext& cx, const Varying& v) {
  if (v.range && v.lo > v.hi) semantic(cx, *v.source, v.pointer, "the range's min must not exceed its max");
}

void check_per_arm(LowerContext& cx, const Origins::Written& where, std::size_t found, int count, const char* what) {
  if (found != 0 && static_cast<int>(found) != count)
    semantic(cx, *where.value, where.pointer,
             "found " + std::to_string(found) + " " + what + " for " + std::to_string(count) + " arms, expected one per arm");
}

}  // namespace

double Varying::draw(Pcg32& rng) const {
  const double u = rng.uniform();
  return range ? lo + (hi - lo) * u : value;
}

bool check_spec(LowerContext& cx, const Spec& s) {
  const std::size_t before = cx.diagnostics.list().size();
  const Spec::Arms& a = s.arms;
  for (const Varying* v : {&a.length, &a.base_radius, &a.tip_radius, &a.flatten, &a.tip_lift, &a.bend, &a.webbing})
    check_range(cx, *v);
  check_per_arm(cx, origin(s, a.angles), a.angles.size(), a.count, "angles");
  check_per_arm(cx, origin(s, a.lengths), a.lengths.size(), a.count, "lengths");
  // Every arm draws its own values from a range: the checks hold for any draw.
  if (a.tip_radius.hi >= a.base_radius.lo)
    semantic(cx, *a.tip_radius.source, a.tip_radius.pointer, "an arm's tip must be narrower than its base");
  const double min_length = a.lengths.empty() ? a.length.lo : *std::min_element(a.lengths.begin(), a.lengths.end());
  if (min_length <= s.disk.radius.hi + a.tip_radius.hi)
    semantic(cx, *a.length.source, a.length.pointer,
             "the arms must reach past the disk: length " + format_number(min_length) + " is not beyond the disk radius " +
                 format_number(s.disk.radius.hi));
  for (const Varying* v : {&s.disk.radius, &s.disk.height, &s.bumps.density, &s.bumps.radius, &s.bumps.inset}) check_range(cx, *v);
  return cx.diagnostics.list().size() == before;
}

}  // namespace reef::compiler::dermasterias
