#include "reef/ops/csg.hpp"

namespace reef {

Box combined_bounds(const Union&, std::span<const Box> children) { return union_of(children); }
Box combined_bounds(const Intersection&, std::span<const Box> children) { return common_of(children); }
Box combined_bounds(const Difference&, std::span<const Box> children) { return first_of(children); }

ChildSizing child_sizing(const Union&, std::size_t) { return ChildSizing::whole; }
ChildSizing child_sizing(const Intersection&, std::size_t) { return ChildSizing::whole; }
ChildSizing child_sizing(const Difference&, std::size_t child) { return child > 0 ? ChildSizing::cut : ChildSizing::whole; }

void write_params(const Union&, ParamWriter&) {}
void write_params(const Intersection&, ParamWriter&) {}
void write_params(const Difference&, ParamWriter&) {}

Union build(std::type_identity<Union>, ParamReader&) { return {}; }
Intersection build(std::type_identity<Intersection>, ParamReader&) { return {}; }
Difference build(std::type_identity<Difference>, ParamReader&) { return {}; }

}  // namespace reef
