// The thesis's findings (NOTES.md) as physical claims, checked by simulation with true-pose
// metrics.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;
using testing_support::runShipped;

const Series& series(const RunResult& r, const std::string& robot, const std::string& name) {
  for (const RobotResult& rr : r.robots)
    if (rr.name == robot)
      if (const Series* s = rr.find(name)) return *s;
  throw std::out_of_range(robot + "/" + name);
}

// robots.<name>.formation: the scenario's yardstick. Giving the offset follower its own offset
// changes nothing; a controller that declares no goal (consensus) gets formation metrics by it.
TEST(ScenarioFormation, TheFollowersOwnGoalMeasuresTheSameAndConsensusIsMeasuredByIt) {
  const RunResult own = runShipped("eight_offset", {"duration=40"});
  const RunResult given =
      runShipped("eight_offset", {"duration=40", "robots.follower.formation={offset: [1, 1]}"});
  EXPECT_EQ(own.hash(), given.hash());
  const RunResult moved = runShipped(
      "eight_offset", {"duration=40", "robots.follower.formation={offset: [1.5, 1], band: 0.2}"});
  EXPECT_NE(metric(moved, "follower", "formation_error_mean"),
            metric(own, "follower", "formation_error_mean"));
  // The trajectories are the same: only what is measured moved.
  EXPECT_EQ(series(moved, "follower", "truth").data, series(own, "follower", "truth").data);

  const RunResult bare = runShipped("consensus4", {"duration=30"});
  for (const RobotResult& r : bare.robots) EXPECT_EQ(r.metrics.count("formation_error_mean"), 0u);
  // consensus4's r0 holds place (-1, 0.75) from its leader in world axes; the leader drives along
  // +x, so that is (-1, 0.75) in its path frame too.
  const RunResult measured =
      runShipped("consensus4", {"duration=30", "robots.r0.formation={offset: [-1, 0.75]}"});
  const double e = metric(measured, "r0", "formation_error_mean");
  EXPECT_TRUE(std::isfinite(e));
  EXPECT_LT(e, 0.6);
  EXPECT_EQ(series(measured, "r0", "truth").data, series(bare, "r0", "truth").data);
}

TEST(DistanceFollower, HoldsTheDistanceFromACommonStart) {
  // Both start at P(0,0): both variants hold d_target to about 0.1 m; the thesis's (3.5)
  // errors were 0.137 m and 0.133 m (the start-up wait included).
  for (const char* variant : {"constant", "hysteresis"}) {
    const RunResult r = runShipped(
        "eight_distance", {std::string("robots.follower.controller.speed_control=") + variant});
    EXPECT_EQ(r.end_reason, EndReason::finished) << variant;
    EXPECT_LT(metric(r, "follower", "distance_error_rms_steady"), 0.1) << variant;
    EXPECT_LT(std::abs(metric(r, "follower", "distance_error_mean_steady")), 0.1) << variant;
    EXPECT_GT(metric(r, "follower", "time_in_formation"), 0.8) << variant;
    EXPECT_LT(metric(r, "follower", "distance_error_abs_mean"), 0.25) << variant;
  }
}

TEST(DistanceFollower, FromFarOnlyTheHysteresisControllerCatchesUp) {
  // Start 2.7 m behind with d_target = 2 m: at constant speed the gap stays; the multi-step
  // speed controller closes it and holds d_target.
  const std::vector<std::string> steady = {"metrics.steady_after=20"};
  auto with = [&](const char* v) {
    std::vector<std::string> o = steady;
    o.push_back(std::string("robots.follower.controller.speed_control=") + v);
    return runShipped("eight_distance_far", o);
  };
  const RunResult constant = with("constant");
  const RunResult hysteresis = with("hysteresis");
  EXPECT_GT(metric(constant, "follower", "distance_error_mean_steady"), 0.3);
  EXPECT_LT(std::abs(metric(hysteresis, "follower", "distance_error_mean_steady")), 0.1);

  // Before the leader stops, the hysteresis follower's distance is within 0.1 m of d_target.
  const Series& d = series(hysteresis, "follower", "formation_distance");
  const std::size_t n = d.data.size();
  for (std::size_t i = n - 1500; i < n - 500; ++i) EXPECT_NEAR(d.data[i], 2.0, 0.1) << i;
  const Series& dc = series(constant, "follower", "formation_distance");
  EXPECT_GT(dc.data[dc.data.size() - 1500], 2.3);
}

TEST(OffsetFollower, SafetyRuleKeepsTheRobotsApart) {
  // A start that puts the follower in the leader's way: with the rule it waits (a braking
  // distance of about (0.5 m/s)^2 / (2 * 1 m/s^2) = 0.125 m short of the margin, at worst);
  // without it the robots meet, as the thesis saw (0.1 m).
  const std::vector<std::string> start = {"robots.follower.start=[0.0, -0.4, 0.785]"};
  std::vector<std::string> off = start;
  off.push_back("robots.follower.controller.safety=false");
  const RunResult with_rule = runShipped("eight_offset", start);
  const RunResult without = runShipped("eight_offset", off);
  EXPECT_GT(metric(with_rule, "follower", "wait_time"), 0.5);
  EXPECT_GE(metric(with_rule, "follower", "min_separation"), 0.5 - 0.125);
  EXPECT_LT(metric(without, "follower", "min_separation"), 0.15);
  EXPECT_EQ(metric(without, "follower", "wait_time"), 0.0);
}

TEST(OffsetFollower, KeepsTheOffsetDistanceOnTheEight) {
  // The distance oscillates around sqrt(2) m; it cannot be held in the outer curves.
  const RunResult r = runShipped("eight_offset");
  EXPECT_EQ(r.end_reason, EndReason::finished);
  EXPECT_LT(std::abs(metric(r, "follower", "distance_error_mean_steady")), 0.3);
  EXPECT_LT(metric(r, "follower", "distance_error_abs_mean_steady"), 0.3);
  const Series& target = series(r, "follower", "formation_target");
  EXPECT_EQ(target.cols, 2u);
  EXPECT_EQ(target.rows(), r.time.size());
  // (2.12) is the sum and the integral its time-weighted version.
  EXPECT_NEAR(metric(r, "follower", "formation_error_integral"),
              metric(r, "follower", "formation_error_sum") * 0.01, 1e-9);
}

TEST(OffsetFollower, SmallerHeadMarginConvergesFaster) {
  // The thesis's observation for its headMargin study, in formsim's terms: the follower first
  // reaches the band around |O| sooner with a smaller margin.
  const RunResult wide = runShipped("eight_offset", {"robots.follower.controller.head_margin=0.4"});
  const RunResult narrow =
      runShipped("eight_offset", {"robots.follower.controller.head_margin=0.1"});
  EXPECT_LT(metric(narrow, "follower", "time_to_formation"),
            0.8 * metric(wide, "follower", "time_to_formation"));
}

TEST(OffsetFollower, GapAwareFilterSurvivesAnOutageThatBreaksTheLastStepFilter) {
  // A 2 s blackout loses path points; the thesis's last-step filter then rejects every later
  // point, the global-average filter (gap-aware) does not.
  auto run = [](const char* filter) {
    return runShipped(
        "eight_offset",
        {"network.outages=[[20, 22]]",
         std::string("robots.follower.controller.point_filter=") + filter, "duration=100"});
  };
  const RunResult last = run("last_step");
  const RunResult global = run("global_average");
  const RunResult none = run("off");
  EXPECT_GT(metric(last, "follower", "formation_error_mean"),
            2.0 * metric(global, "follower", "formation_error_mean"));
  EXPECT_NEAR(metric(global, "follower", "formation_error_mean"),
              metric(none, "follower", "formation_error_mean"), 0.15);
}

TEST(FormationGraph, ChainOfThreeKeepsEachDistanceToItsDirectLeader) {
  // 1 -> 2 -> 3: each follower hears only its direct leader; robot 3 keeps 2 m to robot 2
  // (so 4 m to the root), proving it tracks its own leader's relayed track and position.
  const RunResult r =
      runShipped("eight_distance",
                 {"robots.third={start: [0, 0, 0.785], localization: truth, leader: follower, "
                  "controller: {type: distance_follower, speed: 0.3, d_target: 2.0}}",
                  "duration=150"});
  EXPECT_LT(metric(r, "third", "distance_error_rms_steady"), 0.12);
  EXPECT_LT(metric(r, "follower", "distance_error_rms_steady"), 0.12);
  EXPECT_TRUE(std::isfinite(metric(r, "third", "error_amplification")));
  EXPECT_GT(metric(r, "third", "error_amplification"), 0.0);
}

TEST(FormationGraph, TreeWithTwoFollowersOfOneLeader) {
  const RunResult r =
      runShipped("eight_distance",
                 {"robots.second={start: [0, 0, 0.785], localization: truth, leader: leader, "
                  "controller: {type: distance_follower, speed: 0.3, d_target: 1.0}}"});
  EXPECT_LT(metric(r, "second", "distance_error_rms_steady"), 0.12);
  EXPECT_LT(metric(r, "follower", "distance_error_rms_steady"), 0.12);
}

TEST(FormationGraph, FollowerWithoutLeaderIsRejected) {
  EXPECT_THROW(loadShipped("eight_distance", {"robots.follower.leader=\"\""}), ConfigError);
}

}  // namespace
}  // namespace formsim
