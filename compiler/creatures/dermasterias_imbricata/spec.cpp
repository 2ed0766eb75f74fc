#include "spec.hpp"

#include <algorithm>
#include <stdexcept>

#include "reef/attr/random.hpp"
#include "reef/compiler/lower/access.hpp"

namespace reef::compiler::dermasterias {

namespace {

Varying read_varying(const Value& v, std::string_view key, const std::string& ptr) {
  Varying out;
  out.source = &filled(v, key);
  out.pointer = pointer_append(ptr, key);
  if (out.source->type == Value::Type::mapping) {
    out.range = true;
    out.lo = number(*out.source, "min");
    out.hi = number(*out.source, "max");
  } else {
    out.value = out.lo = out.hi = out.source->number;
  }
  return out;
}

Colour read_colour(const Value& v, std::string_view key) {
  const auto c = colour_from_hex(filled(v, key).text);
  if (!c) throw std::logic_error("dermasterias_imbricata: '" + std::string(key) + "' is not a colour");
  return *c;
}

Spec::Arms read_arms(const Value& arms, const std::string& ap) {
  Spec::Arms a;
  a.count = static_cast<int>(filled(arms, "count").number);
  a.length = read_varying(arms, "length", ap);
  a.base_radius = read_varying(arms, "base_radius", ap);
  a.tip_radius = read_varying(arms, "tip_radius", ap);
  a.flatten = read_varying(arms, "flatten", ap);
  a.tip_lift = read_varying(arms, "tip_lift", ap);
  a.bend = read_varying(arms, "bend", ap);
  a.webbing = read_varying(arms, "webbing", ap);
  a.lengths = numbers(arms, "lengths");
  a.angles = numbers(arms, "angles");
  a.lengths_source = &member(arms, "lengths");
  a.angles_source = &member(arms, "angles");
  a.lengths_pointer = pointer_append(ap, "lengths");
  a.angles_pointer = pointer_append(ap, "angles");
  return a;
}

Spec::Disk read_disk(const Value& disk, const std::string& dp) {
  Spec::Disk d;
  d.radius = read_varying(disk, "radius", dp);
  d.height = read_varying(disk, "height", dp);
  const Value& madreporite = filled(disk, "madreporite");
  d.madreporite_radius = filled(madreporite, "radius").number;
  d.madreporite_offset = filled(madreporite, "offset").number;
  return d;
}

Spec::Bumps read_bumps(const Value& bumps, const std::string& bp) {
  Spec::Bumps b;
  const std::string layout = filled(bumps, "layout").text;
  b.layout = layout == "grid" ? BumpLayout::grid : layout == "centre" ? BumpLayout::centre : BumpLayout::none;
  b.density = read_varying(bumps, "density", bp);
  b.radius = read_varying(bumps, "radius", bp);
  b.inset = read_varying(bumps, "inset", bp);
  b.count = static_cast<int>(filled(bumps, "count").number);
  return b;
}

Spec::Colours read_colours(const Value& colours) {
  Spec::Colours c;
  c.skin = read_colour(colours, "skin");
  c.blotch = read_colour(colours, "blotch");
  c.outline = read_colour(colours, "outline");
  c.oral = read_colour(colours, "oral");
  c.madreporite = read_colour(colours, "madreporite");
  for (const Value& v : filled(colours, "palette").items)
    if (auto col = colour_from_hex(v.text)) c.palette.push_back(*col);
  if (c.palette.empty()) c.palette.push_back(c.blotch);
  return c;
}

void semantic(LowerContext& cx, const Value& where, const std::string& pointer, const std::string& message) {
  cx.diagnostics.error(DiagnosticCode::semantic, where.position, pointer, message).token = where.is_written_scalar();
}

void check_range(LowerContext& cx, const Varying& v) {
  if (v.range && v.lo > v.hi) semantic(cx, *v.source, v.pointer, "the range's min must not exceed its max");
}

void check_per_arm(LowerContext& cx, const Value& where, const std::string& pointer, std::size_t found, int count,
                   const char* what) {
  if (found != 0 && static_cast<int>(found) != count)
    semantic(cx, where, pointer,
             "found " + std::to_string(found) + " " + what + " for " + std::to_string(count) + " arms, expected one per arm");
}

}  // namespace

double Varying::draw(Pcg32& rng) const {
  const double u = rng.uniform();
  return range ? lo + (hi - lo) * u : value;
}

Spec read_spec(const Value& spec, const std::string& ptr) {
  Spec s;
  s.seed = static_cast<std::uint64_t>(filled(spec, "seed").number);
  s.arms = read_arms(filled(spec, "arms"), pointer_append(ptr, "arms"));
  s.disk = read_disk(filled(spec, "disk"), pointer_append(ptr, "disk"));
  s.bumps = read_bumps(filled(spec, "bumps"), pointer_append(ptr, "bumps"));
  s.colours = read_colours(filled(spec, "colours"));
  return s;
}

bool check_spec(LowerContext& cx, const Spec& s) {
  const std::size_t before = cx.diagnostics.list().size();
  const Spec::Arms& a = s.arms;
  for (const Varying* v : {&a.length, &a.base_radius, &a.tip_radius, &a.flatten, &a.tip_lift, &a.bend, &a.webbing})
    check_range(cx, *v);
  check_per_arm(cx, *a.angles_source, a.angles_pointer, a.angles.size(), a.count, "angles");
  check_per_arm(cx, *a.lengths_source, a.lengths_pointer, a.lengths.size(), a.count, "lengths");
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
