#pragma once
#include <span>

#include "reef/math.hpp"

namespace reef {

// F = sum f_i: the classic blend, which bulges where children meet.
struct Sum {};

FieldSample combine(const Sum&, std::span<const FieldSample> children);
// Weight of child i in the attribute blend.
double attribute_weight(const Sum&, const FieldSample& child);

}  // namespace reef
