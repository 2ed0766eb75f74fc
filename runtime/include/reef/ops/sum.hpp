#pragma once
#include "reef/kind.hpp"
#include "reef/ops/combined.hpp"

namespace reef {

// F = sum f_i: the classic blend, which bulges where children meet.
struct Sum {
  static constexpr KindInfo info{"sum", 32, KindRole::combiner};
  static constexpr std::string_view description =
      "Sum blend: F = sum of the children's fields.";
  static constexpr auto params = no_params;
  static constexpr AttributeRule attributes = AttributeRule::weighted;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Sum build(std::type_identity<Sum>, ParamReader& in);

// `children` calls its argument with each child's field and index (see each_of).
template <FieldValue S, ChildStream<S> Children>
Combined<S> combine(const Sum&, Children&& children) {
  S out{};
  children([&](const S& c, std::size_t) { add_to(out, c); });
  return {out, 0};
}
template <FieldValue S>
Combined<S> combine(const Sum& op, std::span<const S> children) { return combine<S>(op, each_of(children)); }

// Weight of child i in the attribute blend.
double attribute_weight(const Sum&, const FieldSample& child);
// A zero child adds nothing: a grid may leave out the children that are zero in its cell.
constexpr bool ignores_zero_children(const Sum&) { return true; }

Box combined_bounds(const Sum& op, std::span<const Box> children);
ChildSizing child_sizing(const Sum& op, std::size_t child);
void write_params(const Sum& op, ParamWriter& out);

}  // namespace reef
