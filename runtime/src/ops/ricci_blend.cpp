#include "reef/ops/ricci_blend.hpp"

namespace reef {

double attribute_weight(const RicciBlend& op, const FieldSample& child) {
  return child.value > 0.0 ? std::pow(child.value, op.exponent) : 0.0;
}

Box combined_bounds(const RicciBlend& op, std::span<const Box> children) {
  return op.exponent < 0 ? common_of(children) : union_of(children);
}
ChildSizing child_sizing(const RicciBlend&, std::size_t) { return ChildSizing::whole; }
void write_params(const RicciBlend& op, ParamWriter& out) { out.number("exponent", op.exponent); }

RicciBlend build(std::type_identity<RicciBlend>, ParamReader& in) { return RicciBlend{in.number("exponent")}; }

}  // namespace reef
