// error_amplification: the ratio of a follower's steady rms distance error to its leader's.
#include "metrics/formation_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace formsim {
namespace {

FormationGoal offsetGoal(double d) {
  FormationGoal g;
  g.kind = FormationGoal::Kind::kOffset;
  g.d_target = d;
  g.band = 0.1;
  g.offset = Vec2(-d, 0.0);
  return g;
}

// A follower held at `distance` from a leader at the origin for `ticks` ticks, steady from t=0.
FormationMetrics heldAt(double distance, int ticks) {
  FormationMetrics m(offsetGoal(1.0), nullptr, 0.0);
  for (int k = 0; k < ticks; ++k)
    m.add(0.01 * k, {-distance, 0.0, 0.0}, {0.0, 0.0, 0.0}, false, 0.01);
  return m;
}

TEST(ErrorAmplification, IsTheRatioOfSteadyRmsErrors) {
  const FormationMetrics leader = heldAt(1.1, 50);    // error 0.1 m
  const FormationMetrics follower = heldAt(1.3, 50);  // error 0.3 m
  EXPECT_NEAR(leader.steadyErrorRms(), 0.1, 1e-12);
  EXPECT_NEAR(errorAmplification(follower, leader), 3.0, 1e-9);
  EXPECT_NEAR(errorAmplification(leader, follower), 1.0 / 3.0, 1e-9);
}

TEST(ErrorAmplification, ALeaderWithoutErrorGivesInfinity) {
  const FormationMetrics leader = heldAt(1.0, 10);  // no error at all
  const FormationMetrics follower = heldAt(1.2, 10);
  EXPECT_TRUE(std::isinf(errorAmplification(follower, leader)));
}

}  // namespace
}  // namespace formsim
