#include "reef/field/kernel.hpp"

#include <gtest/gtest.h>

namespace reef {
namespace {

TEST(Kernel, WyvillIsHalfAtTheTabulatedDistance) {
  const double d = 0.454202;
  EXPECT_NEAR(kernel_at(Kernel::wyvill, d * d).value, 0.5, 1e-6);
  EXPECT_NEAR(kernel_iso_fraction(Kernel::wyvill), 0.454202, 1e-6);
}

TEST(Kernel, SoftObjectsIsHalfAtHalfTheSupport) {
  EXPECT_NEAR(kernel_at(Kernel::soft_objects, 0.25).value, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(kernel_iso_fraction(Kernel::soft_objects), 0.5);
}

TEST(Kernel, OneOnTheSkeletonAndZeroFromTheSupportOn) {
  for (Kernel k : {Kernel::wyvill, Kernel::soft_objects}) {
    EXPECT_DOUBLE_EQ(kernel_at(k, 0.0).value, 1.0);
    EXPECT_DOUBLE_EQ(kernel_at(k, 1.0).value, 0.0);
    EXPECT_DOUBLE_EQ(kernel_at(k, 1.5).value, 0.0);
    EXPECT_NEAR(kernel_at(k, 1.0 - 1e-12).value, 0.0, 1e-9);
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifferences) {
  for (Kernel k : {Kernel::wyvill, Kernel::soft_objects})
    for (double s = 0.05; s < 0.96; s += 0.1) {
      const double h = 1e-6;
      const double numeric = (kernel_at(k, s + h).value - kernel_at(k, s - h).value) / (2 * h);
      EXPECT_NEAR(kernel_at(k, s).derivative, numeric, 1e-6) << kernel_name(k) << " at s=" << s;
    }
}

TEST(Kernel, SupportIsDerivedFromTheSurfaceRadius) {
  EXPECT_NEAR(support_for_surface_radius(Kernel::wyvill, 1.0), 1.0 / 0.454202, 1e-5);
  EXPECT_DOUBLE_EQ(support_for_surface_radius(Kernel::soft_objects, 1.0), 2.0);
}

TEST(Kernel, NamesRoundTrip) {
  for (Kernel k : {Kernel::wyvill, Kernel::soft_objects}) EXPECT_EQ(kernel_from_name(kernel_name(k)), k);
  EXPECT_FALSE(kernel_from_name("gaussian").has_value());
}

}  // namespace
}  // namespace reef
