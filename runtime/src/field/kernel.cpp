#include "reef/field/kernel.hpp"

#include <cmath>

namespace reef {

KernelValue kernel_at(Kernel k, double s) {
  if (s >= 1.0) return {0.0, 0.0};
  if (s < 0.0) s = 0.0;
  switch (k) {
    case Kernel::wyvill: {
      const double u = 1.0 - s;
      return {u * u * u, -3.0 * u * u};
    }
    case Kernel::soft_objects: {
      const double s2 = s * s;
      return {1.0 - 4.0 / 9.0 * s2 * s + 17.0 / 9.0 * s2 - 22.0 / 9.0 * s,
              -(2.0 / 9.0) * (6.0 * s - 11.0) * (s - 1.0)};
    }
  }
  return {0.0, 0.0};
}

double kernel_value(Kernel k, double s) {
  if (s >= 1.0) return 0.0;
  if (s < 0.0) s = 0.0;
  switch (k) {
    case Kernel::wyvill: {
      const double u = 1.0 - s;
      return u * u * u;
    }
    case Kernel::soft_objects: {
      const double s2 = s * s;
      return 1.0 - 4.0 / 9.0 * s2 * s + 17.0 / 9.0 * s2 - 22.0 / 9.0 * s;
    }
  }
  return 0.0;
}

double kernel_iso_fraction(Kernel k) {
  switch (k) {
    case Kernel::wyvill:
    {
      // (1 - s)^3 = 1/2  =>  s = 1 - 2^(-1/3). Every field value needs it: computed once.
      static const double fraction = std::sqrt(1.0 - std::cbrt(0.5));
      return fraction;
    }
    case Kernel::soft_objects:
      return 0.5;
  }
  return 0.5;
}

std::string_view kernel_name(Kernel k) {
  switch (k) {
    case Kernel::wyvill: return "wyvill";
    case Kernel::soft_objects: return "soft_objects";
  }
  return "wyvill";
}

std::optional<Kernel> kernel_from_name(std::string_view name) {
  if (name == "wyvill") return Kernel::wyvill;
  if (name == "soft_objects") return Kernel::soft_objects;
  return std::nullopt;
}

Kernel read_kernel(ParamReader& in) { return kernel_from_name(in.name("kernel")).value_or(Kernel::wyvill); }

}  // namespace reef
