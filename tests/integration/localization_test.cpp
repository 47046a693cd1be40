// The localisation claims of the thesis and the issue, checked in the full loop: AMCL bounded
// by the thesis's e_max = 10 cm, odometry drifting, kidnapping recovery, global localisation.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;
using testing_support::runShipped;

double positionError(const Simulation& sim, std::size_t robot) {
  return (sim.estimate(robot).position() - sim.truePose(robot).position()).norm();
}

TEST(AmclSim, BothRobotsStayWithinTenCentimetresOnTheEight) {
  for (const char* scenario : {"eight_distance_amcl", "eight_offset_amcl"}) {
    const RunResult r = runShipped(scenario);
    EXPECT_EQ(r.end_reason, EndReason::finished) << scenario;
    for (const char* robot : {"leader", "follower"}) {
      EXPECT_LE(metric(r, robot, "localization_error_max"), 0.10) << scenario << " " << robot;
      EXPECT_LT(metric(r, robot, "heading_error_rms"), 0.05) << scenario << " " << robot;
    }
  }
}

TEST(AmclSim, OdometryDriftsLapAfterLapWhileAmclStaysBounded) {
  const ScenarioSpec spec = loadShipped("eight_single_amcl", {"robots.solo.path.laps=3"});
  Simulation sim(spec, builtinControllers());
  const double lap_time = 60.0;  // s; a lap of the Eight takes about 64 s at 0.3 m/s
  std::vector<double> odom_err, amcl_err;
  double amcl_max = 0.0;
  while (!sim.done()) {
    sim.step();
    const double t = static_cast<double>(sim.tick()) * spec.dt;
    if (t > 2.0) amcl_max = std::max(amcl_max, positionError(sim, 0));
    if (t >= (static_cast<double>(odom_err.size()) + 1.0) * lap_time && odom_err.size() < 3) {
      odom_err.push_back((sim.odometry(0).position() - sim.truePose(0).position()).norm());
      amcl_err.push_back(positionError(sim, 0));
    }
  }
  ASSERT_EQ(odom_err.size(), 3u);
  EXPECT_GT(odom_err[1], 1.3 * odom_err[0]);
  EXPECT_GT(odom_err[2], 1.2 * odom_err[1]);
  EXPECT_GT(odom_err[2], 0.3);
  EXPECT_LE(amcl_max, 0.10);
  for (double e : amcl_err) EXPECT_LT(e, 0.10);
}

TEST(AmclSim, KidnappedRobotIsFoundAgainWithRecovery) {
  // Teleported 1.5 m at t = 20 s: with augmented MCL (recovery_alpha_slow/fast) the filter
  // injects random particles and is back under 10 cm within 40 s.
  const ScenarioSpec spec = loadShipped(
      "eight_single_amcl", {"robots.solo.amcl.recovery_alpha_slow=0.001",
                            "robots.solo.amcl.recovery_alpha_fast=0.1", "robots.solo.path.laps=3"});
  Simulation sim(spec, builtinControllers());
  const std::uint64_t kidnap = 2000;
  double recovered_at = -1.0;
  int good_ticks = 0;
  while (!sim.done() && sim.tick() < kidnap + 6000) {
    if (sim.tick() == kidnap) {
      const Pose2 p = sim.truePose(0);
      sim.teleport(0, {p.x - 1.5, p.y, p.theta + 0.5});
    }
    sim.step();
    if (sim.tick() > kidnap + 10) {
      good_ticks = positionError(sim, 0) < 0.1 ? good_ticks + 1 : 0;
      // Recovered: 2 s in a row under 10 cm.
      if (good_ticks >= 200 && recovered_at < 0.0)
        recovered_at = static_cast<double>(sim.tick() - kidnap - 200) * spec.dt;
    }
  }
  ASSERT_GE(recovered_at, 0.0) << "not recovered within 60 s";
  EXPECT_LT(recovered_at, 40.0);
  std::printf("kidnapping: recovered %.1f s after the teleport\n", recovered_at);
}

TEST(AmclSim, GlobalLocalisationConvergesInTheLab) {
  const ScenarioSpec spec =
      loadShipped("eight_single_amcl", {"robots.solo.amcl.global_localization=true"});
  Simulation sim(spec, builtinControllers());
  double converged_at = -1.0;
  int good_ticks = 0;
  while (!sim.done() && sim.tick() < 6000) {
    sim.step();
    good_ticks = positionError(sim, 0) < 0.1 ? good_ticks + 1 : 0;
    if (good_ticks >= 200 && converged_at < 0.0)
      converged_at = static_cast<double>(sim.tick() - 200) * spec.dt;
  }
  ASSERT_GE(converged_at, 0.0) << "no convergence within 60 s";
  EXPECT_LT(converged_at, 30.0);
  std::printf("global localisation: converged after %.1f s\n", converged_at);
}

}  // namespace
}  // namespace formsim
