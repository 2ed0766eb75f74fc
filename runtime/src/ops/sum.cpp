#include "reef/ops/sum.hpp"

namespace reef {

double attribute_weight(const Sum&, const FieldSample& child) { return child.value; }

Box combined_bounds(const Sum&, std::span<const Box> children) { return union_of(children); }
ChildSizing child_sizing(const Sum&, std::size_t) { return ChildSizing::whole; }
void write_params(const Sum&, ParamWriter&) {}

Sum build(std::type_identity<Sum>, ParamReader&) { return {}; }

}  // namespace reef
