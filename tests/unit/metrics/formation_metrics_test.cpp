// error_amplification: the ratio of a follower's steady rms distance error to its leader's;
// error_peak_amplification: the same for the steady peak |error| (L-infinity string stability).
#include "metrics/formation_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

// A follower whose distance to a leader at the origin is distances[k] at tick k, steady from t=0.
FormationMetrics through(const std::vector<double>& distances) {
  FormationMetrics m(offsetGoal(1.0), nullptr, 0.0);
  for (std::size_t k = 0; k < distances.size(); ++k)
    m.add(0.01 * static_cast<double>(k), {-distances[k], 0.0, 0.0}, {0.0, 0.0, 0.0}, false, 0.01);
  return m;
}

TEST(ErrorPeakAmplification, IsTheRatioOfSteadyPeakErrorsOfEitherSign) {
  // The leader's errors peak at 0.2 m; the follower's at -0.5 m (too near), with a smaller rms
  // share of time: the L-infinity ratio is 2.5 whatever the rms ratio says.
  const FormationMetrics leader = through({1.1, 1.2, 1.1, 1.0, 0.9});
  const FormationMetrics follower = through({1.0, 1.0, 0.5, 1.0, 1.1});
  EXPECT_NEAR(leader.steadyErrorPeak(), 0.2, 1e-12);
  EXPECT_NEAR(follower.steadyErrorPeak(), 0.5, 1e-12);
  EXPECT_NEAR(errorPeakAmplification(follower, leader), 2.5, 1e-9);
  EXPECT_NE(errorPeakAmplification(follower, leader), errorAmplification(follower, leader));
}

TEST(ErrorPeakAmplification, IsNaNBeforeTheSteadyPart) {
  FormationMetrics never(offsetGoal(1.0), nullptr, 100.0);  // steady only after 100 s
  never.add(0.0, {-1.5, 0.0, 0.0}, {0.0, 0.0, 0.0}, false, 0.01);
  EXPECT_TRUE(std::isnan(never.steadyErrorPeak()));
  EXPECT_TRUE(std::isnan(errorPeakAmplification(never, heldAt(1.1, 10))));
  EXPECT_TRUE(undefinedUntilFormed("error_peak_amplification"));
}

}  // namespace
}  // namespace formsim
