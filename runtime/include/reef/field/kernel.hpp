#pragma once
// Field kernels K(s), s = d^2 / R^2: 1 on the skeleton, 0 from the support radius R on.
#include <cstdint>
#include <string_view>
#include <optional>

#include "reef/kind.hpp"

namespace reef {

enum class Kernel : std::uint8_t {
  wyvill = 1,        // (1 - s)^3, the BlobTree's kernel
  soft_objects = 2,  // Wyvill, McPheeters and Wyvill 1986
};

struct KernelValue {
  double value;       // K(s)
  double derivative;  // dK/ds
};

KernelValue kernel_at(Kernel k, double s);
// K(s) alone, the same arithmetic as kernel_at's value.
double kernel_value(Kernel k, double s);

// Distance d / R at which the kernel equals the iso value 0.5.
double kernel_iso_fraction(Kernel k);

// Support radius R that puts the surface at distance r from the skeleton.
inline double support_for_surface_radius(Kernel k, double r) { return r / kernel_iso_fraction(k); }

std::string_view kernel_name(Kernel k);
std::optional<Kernel> kernel_from_name(std::string_view name);

// The spec's `kernel`, shared by every skeletal primitive: described once, here.
inline constexpr std::string_view kernel_names[] = {"wyvill", "soft_objects"};
inline constexpr Param kernel_param{.key = "kernel",
                                    .type = ParamType::name,
                                    .description = "Field kernel: wyvill (1-s)^3 or soft_objects (Wyvill, McPheeters, Wyvill 1986).",
                                    .fallback = ParamDefault::of("wyvill"),
                                    .names = kernel_names};
Kernel read_kernel(ParamReader& in);

}  // namespace reef
