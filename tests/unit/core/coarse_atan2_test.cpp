// coarseAtan2 keeps within its stated error everywhere: every octant, the axes, tiny and huge
// arguments, the origin.
#include "core/coarse_atan2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"

namespace formsim {
namespace {

TEST(CoarseAtan2, StaysWithinItsErrorBoundOnEveryBearing) {
  double worst = 0.0;
  constexpr int kSteps = 2000000;
  for (int k = 0; k <= kSteps; ++k) {
    const double a = -std::numbers::pi + 2.0 * std::numbers::pi * k / kSteps;
    for (const double r : {1e-300, 1e-9, 1.0, 37.5, 1e12}) {
      const double y = r * std::sin(a), x = r * std::cos(a);
      worst = std::max(worst, std::abs(coarseAtan2(y, x) - std::atan2(y, x)));
    }
  }
  RandomStream rng(3);
  for (int k = 0; k < 1000000; ++k) {
    const double y = rng.uniform(-5.0, 5.0), x = rng.uniform(-5.0, 5.0);
    worst = std::max(worst, std::abs(coarseAtan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, kCoarseAtan2Error);
  EXPECT_GT(worst, 0.1 * kCoarseAtan2Error) << "the bound should be tight enough to matter";
  EXPECT_EQ(coarseAtan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(coarseAtan2(0.0, -1.0), std::numbers::pi, kCoarseAtan2Error);
  EXPECT_NEAR(coarseAtan2(-1.0, 0.0), -0.5 * std::numbers::pi, kCoarseAtan2Error);
}

}  // namespace
}  // namespace formsim
