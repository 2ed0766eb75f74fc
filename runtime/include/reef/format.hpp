#pragma once
#include <string>

namespace reef {

// A number as messages print it: integers without a decimal point (270, not 270.000000),
// others in their shortest exact form (1.5, 0.25), or to 6 significant digits when that
// form is long (0.212207 for a computed 0.21220659078919378).
std::string format_number(double x);

}  // namespace reef
