#pragma once
#include <string>

#include "reef/compiler/lower/context.hpp"

namespace reef::compiler {

// The leather star Dermasterias imbricata, as the paper's section 5.2 builds it: cone
// arms on a circle around a high disk, and point-primitive bumps moved onto the surface,
// pushed in by seeded offsets and joined to the arms by controlled blending.
NodeId lower_dermasterias(LowerContext& cx, const Value& spec, const std::string& ptr);

}  // namespace reef::compiler
