#pragma once
#include <string>

#include "reef/compiler/lower/context.hpp"
#include "reef/compiler/schema/kind_schema.hpp"

namespace reef::compiler {

// The leather star Dermasterias imbricata, as the paper's section 5.2 builds it: cone
// arms on a circle around a high disk, and point-primitive bumps moved onto the surface,
// pushed in by seeded offsets and joined to the arms by controlled blending (with a thin
// skin of their own arm and the disk, never another arm). The star lies on the substrate:
// its oral side is flat on y = 0 up to where the tips lift. Ranges draw once per arm for
// length, widths, lift and bend; the madreporite sits on the disk. Every value comes from
// the schema's defaults, which the validator fills in.
NodeId lower_dermasterias(LowerContext& cx, const Value& spec, const std::string& ptr);

// Its schema, from the parameters params.cpp declares.
KindSchema dermasterias_schema();

}  // namespace reef::compiler
