#include "spec.hpp"

#include <stdexcept>

#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/phyllotaxis.hpp"

namespace reef::compiler::stomphia {

namespace {

double need(const Value& v, std::string_view key) { return filled(v, key).number; }
Colour need_colour(const Value& v, std::string_view key) {
  const auto c = colour_from_hex(filled(v, key).text);
  if (!c) throw std::logic_error("stomphia_coccinea: '" + std::string(key) + "' is not a colour");
  return *c;
}

BodySpec read_body(const Value& b) {
  return {need(b, "height"), need(b, "base_radius"), need(b, "disk_radius"), need(b, "column_radius"),
          need(b, "base_irregularity")};
}

TentacleSpec read_tentacles(const Value& t) {
  TentacleSpec s;
  s.emergent = filled(t, "mode").text == "emergent";
  // .number, not .integer: the schema's integers include 6.0, whose .integer is 0.
  for (const Value& c : filled(t, "cycles").items) s.cycles.push_back(static_cast<int>(c.number));
  const Value& div = filled(t, "divergence_angle");
  s.divergence = div.type == Value::Type::string ? kGoldenAngleDegrees : div.number;
  s.length = need(t, "length"), s.inner_length = need(t, "inner_length");
  s.base_radius = need(t, "base_radius"), s.tip_radius = need(t, "tip_radius");
  s.tip_fraction = need(t, "tip_fraction"), s.irregularity = need(t, "irregularity");
  s.spacing = need(t, "spacing"), s.blend = need(t, "blend"), s.upright = need(t, "upright");
  s.clear_radius = need(t, "clear_radius"), s.clearance = need(t, "clearance");
  s.position_irregularity = need(t, "position_irregularity"), s.noise_scale = need(t, "noise_scale");
  s.margin_bend = need(t, "margin_bend"), s.inner_bend = need(t, "inner_bend"), s.random_bend = need(t, "random_bend");
  s.bend_variation = need(t, "bend_variation"), s.centre_variation = need(t, "centre_variation");
  s.range_variation = need(t, "range_variation"), s.orientation_variation = need(t, "orientation_variation");
  return s;
}

Palette read_palette(const Value& c) {
  return {need_colour(c, "column"), need_colour(c, "column_patch"), need_colour(c, "disk"),
          need_colour(c, "disk_patch"), need_colour(c, "tentacle"), need_colour(c, "ring"),
          need_colour(c, "spot"), need_colour(c, "mouth")};
}

}  // namespace

const Value& Source::at(std::string_view group, std::string_view key) const {
  return group.empty() ? member(spec, key) : member(member(spec, group), key);
}

std::string Source::pointer_of(std::string_view group, std::string_view key) const {
  return group.empty() ? pointer_append(pointer, std::string(key))
                       : pointer_append(pointer_append(pointer, std::string(group)), std::string(key));
}

Spec read_spec(const Value& v) {
  const Value& m = filled(v, "mouth");
  const Value& b = filled(v, "bend");
  return {need(v, "seed"),
          read_body(filled(v, "body")),
          {need(m, "length"), need(m, "width"), need(m, "depth")},
          read_tentacles(filled(v, "tentacles")),
          {need(b, "angle"), need(b, "radius"), need(b, "turn")},
          read_palette(filled(v, "colours"))};
}

void report(LowerContext& cx, const Source& src, std::string_view group, std::string_view key, const std::string& message) {
  const Value& where = src.at(group, key);
  cx.diagnostics.error(DiagnosticCode::semantic, where.position, src.pointer_of(group, key), message).token =
      where.is_written_scalar();
}

bool check_spec(LowerContext& cx, const Spec& s, const Source& src) {
  const BodySpec& b = s.body;
  const MouthSpec& m = s.mouth;
  const TentacleSpec& t = s.tentacles;
  if (b.column_radius >= b.base_radius || b.column_radius >= b.disk_radius)
    report(cx, src, "body", "column_radius",
           "the column must be narrower than both the base and the disk (paper, section 3.1): found " +
               format_number(b.column_radius) + ", base " + format_number(b.base_radius) + ", disk " +
               format_number(b.disk_radius));
  if (m.length / 2 + m.width >= b.disk_radius * 0.8)
    report(cx, src, "mouth", "length",
           "the mouth must be narrower than the disk: its half length plus width must stay within 80% of the disk radius");
  if (m.depth >= b.height * 0.5)
    report(cx, src, "mouth", "depth",
           "the mouth slit must stay in the upper half of the column: depth " + format_number(m.depth) + " cm, column " +
               format_number(b.height) + " cm");
  int total = 0;
  for (int c : t.cycles) total += c;
  if (!t.emergent && (total < 1 || total > 200))
    report(cx, src, "tentacles", "cycles", "the tentacle cycles add up to " + std::to_string(total) + ", expected 1 to 200");
  if (t.tip_radius > t.base_radius)
    report(cx, src, "tentacles", "tip_radius", "a tentacle's tip must not be wider than its base");
  if (t.clear_radius < m.length / 2 && !cx.diagnostics.has_errors())
    report(cx, src, "tentacles", "clear_radius",
           "the tentacle-free centre (" + format_number(t.clear_radius) + " cm) must hold the mouth, half of whose length is " +
               format_number(m.length / 2) + " cm");
  return !cx.diagnostics.has_errors();
}

}  // namespace reef::compiler::stomphia
