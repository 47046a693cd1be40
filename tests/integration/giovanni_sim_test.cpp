// Physical claims about the Giovanni path follower, checked in the full simulation (Box2D,
// wheel limits, encoders).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;
using testing_support::runShipped;

constexpr double kPi = std::numbers::pi;

struct Start {
  double x, y, theta;
};

// A 6 m line along +x inside the 13 m x 7 m room; the robot starts off it, possibly facing away.
TEST(GiovanniSim, ConvergesToALineFromManyStartsNeverDrivingBackwards) {
  const std::vector<Start> starts = {{0, 1.0, 0},       {0, -1.0, 0},
                                     {0, 1.5, kPi},     {0, -0.8, -kPi / 2},
                                     {0, 0.5, kPi / 2}, {-1, 2.0, -3 * kPi / 4},
                                     {0, 0, kPi},       {0.5, -1.5, 2.5}};
  for (const Start& s : starts) {
    std::ostringstream start;
    start << "robots.solo.start=[" << s.x << ", " << s.y << ", " << s.theta << "]";
    const ScenarioSpec spec =
        loadShipped("eight_single", {"robots.solo.localization=truth",
                                     "robots.solo.path={type: line, from: [0, 0], to: [6, 0]}",
                                     start.str(), "duration=60"});
    Simulation sim(spec, builtinControllers());
    Pose2 prev = sim.truePose(0);
    double max_late_error = 0.0;
    while (!sim.done()) {
      sim.step();
      const Pose2 now = sim.truePose(0);
      // Never backwards: each step's displacement points along the heading (Box2D stores
      // positions in float, so allow 10 um of rounding).
      const Vec2 d = now.position() - prev.position();
      ASSERT_GE(d.dot(prev.heading()), -1e-5) << start.str() << " tick " << sim.tick();
      ASSERT_GE(sim.command(0).v, 0.0);
      if (now.x > 4.5) max_late_error = std::max(max_late_error, std::abs(now.y));
      prev = now;
    }
    EXPECT_LT(max_late_error, 0.01) << start.str();
    EXPECT_GT(sim.truePose(0).x, 5.9) << start.str() << " did not reach the end";
  }
}

TEST(GiovanniSim, FollowsTheEightClosely) {
  // With the true pose, the cross-track error on the Eight is millimetres.
  const RunResult truth = runShipped("eight_single", {"robots.solo.localization=truth"});
  EXPECT_EQ(truth.end_reason, EndReason::finished);
  EXPECT_LT(metric(truth, "solo", "path_error_rms"), 0.005);
  EXPECT_LT(metric(truth, "solo", "path_error_max"), 0.02);
  // On odometry the controller tracks its belief within 3 cm (the target).
  const RunResult odo = runShipped("eight_single");
  EXPECT_LT(metric(odo, "solo", "tracking_error_rms"), 0.03);
  EXPECT_NEAR(metric(odo, "solo", "distance_travelled"), 19.4, 0.5);
}

TEST(GiovanniSim, SystematicWheelErrorsMakeOdometryDriftWithDistance) {
  // UMBmark E_b and E_d: odometry error grows lap after lap.
  const ScenarioSpec spec =
      loadShipped("eight_single", {"robots.solo.localization=truth", "robots.solo.path.laps=3",
                                   "robots.solo.encoders.noise_density=0",
                                   "robots.solo.encoders.slip_rate=0", "duration=400"});
  Simulation sim(spec, builtinControllers());
  std::vector<double> err_at_lap;
  const double lap_time = 19.45 / 0.3;
  int lap = 1;
  while (!sim.done()) {
    sim.step();
    if (static_cast<double>(sim.tick()) * spec.dt >= lap * lap_time && lap <= 3) {
      err_at_lap.push_back((sim.odometry(0).position() - sim.truePose(0).position()).norm());
      ++lap;
    }
  }
  ASSERT_EQ(err_at_lap.size(), 3u);
  EXPECT_GT(err_at_lap[1], 1.5 * err_at_lap[0]);
  EXPECT_GT(err_at_lap[2], 1.2 * err_at_lap[1]);
  // Without systematic errors and noise the same drive keeps odometry within a few mm.
  const RunResult clean = runShipped(
      "eight_single", {"robots.solo.body.e_d=1", "robots.solo.body.e_b=1",
                       "robots.solo.encoders.noise_density=0", "robots.solo.encoders.slip_rate=0"});
  EXPECT_LT(metric(clean, "solo", "odometry_error_final"), 0.01);
}

TEST(GiovanniSim, CollisionsWithWallsAreCounted) {
  // Drive straight into the room's wall: contacts are counted, never ignored.
  const RunResult r =
      runShipped("eight_single", {"robots.solo.localization=truth",
                                  "robots.solo.path={type: line, from: [0, 0], to: [20, 0]}",
                                  "robots.solo.start=[0, 0, 0]", "duration=40"});
  EXPECT_GE(metric(r, "solo", "collisions"), 1.0);
  EXPECT_GT(metric(r, "solo", "contact_time"), 1.0);
}

}  // namespace
}  // namespace formsim
