// RunMetrics: one tick view feeds every robot's metrics; the chain metric needs a leader that
// holds a formation itself.
#include "metrics/run_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace formsim {
namespace {

FormationGoal behind(double d) {
  FormationGoal g;
  g.kind = FormationGoal::Kind::kOffset;
  g.d_target = d;
  g.offset = Vec2(-d, 0.0);
  return g;
}

// A leader L at x, follower F1 1.1 m behind it (goal 1 m), F2 1.3 m behind F1 (goal 1 m).
std::vector<RobotTick> chainAt(double x) {
  std::vector<RobotTick> r(3);
  const double xs[3] = {x, x - 1.1, x - 2.4};
  for (std::size_t i = 0; i < 3; ++i) {
    r[i].truth_before = {xs[i] - 0.01, 0.0, 0.0};
    r[i].truth = {xs[i], 0.0, 0.0};
    r[i].estimate = r[i].truth_before;  // perfect localisation of the pose sensing used
    r[i].odom = r[i].truth;
  }
  return r;
}

std::vector<RobotMetricsSetup> chainSetup() {
  std::vector<RobotMetricsSetup> s(3);
  s[1].leader = 0;
  s[1].formation = behind(1.0);
  s[2].leader = 1;
  s[2].formation = behind(1.0);
  for (RobotMetricsSetup& r : s) r.localized = true;
  return s;
}

TEST(RunMetrics, ChainFollowersGetErrorAmplification) {
  RunMetrics m(chainSetup(), 0.0);
  for (int k = 0; k < 20; ++k) {
    const std::vector<RobotTick> robots = chainAt(0.01 * k);
    m.add({static_cast<std::uint64_t>(k), 0.01, 0.01 * (k + 1), robots});
  }
  EXPECT_EQ(m.formation(0), nullptr);
  ASSERT_NE(m.formation(1), nullptr);
  MetricMap leader, f1, f2;
  m.write(0, leader);
  m.write(1, f1);
  m.write(2, f2);
  EXPECT_EQ(leader.count("distance_error_rms"), 0u);
  EXPECT_EQ(f1.count("error_amplification"), 0u);  // its leader holds no formation
  ASSERT_EQ(f2.count("error_amplification"), 1u);
  EXPECT_NEAR(f2.at("error_amplification"), 3.0, 1e-9);  // 0.3 m against 0.1 m
  EXPECT_NEAR(f1.at("distance_error_rms"), 0.1, 1e-9);
}

TEST(RunMetrics, SeparationLocalisationAndDistanceFromOneView) {
  RunMetrics m(chainSetup(), 0.0);
  std::vector<RobotTick> robots = chainAt(0.0);
  robots[0].contacts_begun = 2;
  robots[0].touching = true;
  m.add({0, 0.01, 0.01, robots});
  MetricMap out;
  m.write(0, out);
  EXPECT_NEAR(out.at("min_separation"), 1.1, 1e-12);
  // Judged against the truth the estimate was formed from (truth_before): no error.
  EXPECT_EQ(out.at("localization_error_max"), 0.0);
  EXPECT_NEAR(out.at("distance_travelled"), 0.01, 1e-12);
  EXPECT_EQ(out.at("collisions"), 2.0);
  EXPECT_DOUBLE_EQ(out.at("contact_time"), 0.01);
}

TEST(RunMetrics, GroundTruthLocalisationHasNoLocalisationMetrics) {
  std::vector<RobotMetricsSetup> s(1);
  RunMetrics m(s, -1.0);
  std::vector<RobotTick> robots(1);
  m.add({0, 0.01, 0.01, robots});
  MetricMap out;
  m.write(0, out);
  EXPECT_EQ(out.count("localization_error_rms"), 0u);
  EXPECT_EQ(out.count("min_separation"), 0u);  // alone
  EXPECT_EQ(out.count("path_error_rms"), 0u);  // no path
  EXPECT_EQ(out.count("distance_travelled"), 1u);
}

}  // namespace
}  // namespace formsim
