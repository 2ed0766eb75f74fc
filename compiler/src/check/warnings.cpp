#include "reef/compiler/check/warnings.hpp"

#include <string>

namespace reef::compiler {

namespace {

constexpr const char* kAxes = "xyz";

const Value* written(const Value& v, std::string_view key) {
  const Value* m = v.find(key);
  return m && !m->is_default ? m : nullptr;
}

// A grid's spacing along an axis that has one copy moves nothing. Said when that value is
// one of its own (not 0, and unlike the spacing of every axis that has copies): a uniform
// [1, 1, 1] is one spacing written three times, not a value that was meant to act.
void grid_spacing(const Value& v, const std::string& ptr, Diagnostics& d) {
  const Value* counts = v.find("counts");
  const Value* spacing = written(v, "spacing");
  if (!counts || !spacing || counts->items.size() != 3 || spacing->items.size() != 3) return;
  const auto spread = [&](std::size_t k) { return counts->items[k].number > 1; };
  for (std::size_t k = 0; k < 3; ++k) {
    const Value& s = spacing->items[k];
    if (spread(k) || s.number == 0) continue;
    bool others = false, same = false;
    for (std::size_t j = 0; j < 3; ++j)
      if (spread(j)) {
        others = true;
        same = same || spacing->items[j].number == s.number;
      }
    if (!others || same) continue;
    d.warning(DiagnosticCode::has_no_effect, s.position, pointer_append(pointer_append(ptr, "spacing"), k),
              std::string("the spacing along ") + kAxes[k] + " (" + format_number(s.number) + ") has no effect: counts" +
                  " along " + kAxes[k] + " is 1",
              "write 0 there, or more than one copy along " + std::string(1, kAxes[k]))
        .token = true;
  }
}

// A phyllotaxis's cycle_scale past its listed cycles: no cycle takes those values.
void cycle_scales(const Value& v, const std::string& ptr, Diagnostics& d) {
  const Value* cycles = v.find("cycles");
  const Value* scales = written(v, "cycle_scale");
  if (!cycles || !scales || cycles->type != Value::Type::sequence) return;
  const std::size_t n = cycles->items.size();
  if (scales->items.size() <= n) return;
  const Value& first = scales->items[n];
  d.warning(DiagnosticCode::has_no_effect, first.position, pointer_append(pointer_append(ptr, "cycle_scale"), n),
            "cycle_scale has " + count_of(scales->items.size(), "value", "values") + " for " +
                count_of(n, "cycle", "cycles") + ": the values from this one on have no effect",
            "list one scale per cycle, or add the cycles to 'cycles'")
      .token = true;
}

void walk(const Value& v, const std::string& ptr, Diagnostics& d) {
  if (v.type == Value::Type::sequence) {
    for (std::size_t i = 0; i < v.items.size(); ++i) walk(v.items[i], pointer_append(ptr, i), d);
    return;
  }
  if (v.type != Value::Type::mapping) return;
  if (const Value* kind = v.find("kind"); kind && kind->type == Value::Type::string) {
    if (kind->text == "grid") grid_spacing(v, ptr, d);
    if (kind->text == "phyllotaxis") cycle_scales(v, ptr, d);
  }
  for (const Member& m : v.members) walk(m.value, pointer_append(ptr, m.key), d);
}

std::string box_text(const Box& b) {
  const auto v = [](vec3 p) {
    return "[" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z) + "]";
  };
  return v(b.lo) + " to " + v(b.hi);
}

// The item's box holds its whole surface: when it misses the bounds, so does every point
// of the surface, and the compile is certain to fail.
void items_outside_bounds(const CompiledSpec& spec, Diagnostics& d) {
  if (!spec.bounds) return;
  const Box& want = *spec.bounds;
  for (const SceneItem& item : spec.items) {
    const Box& got = spec.tree.node(item.root).bounds;
    if (got.empty()) continue;
    bool meets = true;
    for (int k = 0; k < 3; ++k) meets = meets && got.lo[k] <= want.hi[k] && got.hi[k] >= want.lo[k];
    if (meets) continue;
    d.warning(DiagnosticCode::outside_bounds, item.position, item.pointer,
              "scene item '" + item.name + "' lies wholly outside mesh.bounds: its box " + box_text(got) +
                  " does not meet the bounds " + box_text(want) + ", so compiling it fails",
              "move the item, or widen mesh.bounds");
  }
}

}  // namespace

void warn_about(const Value& doc, const CompiledSpec& spec, Diagnostics& diagnostics) {
  walk(doc, "", diagnostics);
  items_outside_bounds(spec, diagnostics);
}

}  // namespace reef::compiler
