// The wander controller's pieces: what a scan says about the way ahead, the avoidance decision,
// the random walk's bounds and the parameter checks against the body.
#include "control/wander_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace formsim {
namespace {

constexpr double kPi = std::numbers::pi;

// 24 beams around the robot (15 deg apart, the first straight behind), all reading `range`.
LaserScan ring(double range, double range_max = 4.0) {
  LaserScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / 24.0;
  s.range_max = range_max;
  s.ranges.assign(24, range);
  return s;
}

std::size_t beamAt(double deg) {
  return static_cast<std::size_t>(std::lround((deg + 180.0) / 15.0));
}

TEST(FrontClearance, SeesOnlyTheFrontSector) {
  LaserScan s = ring(4.0);
  s.ranges[beamAt(120)] = 0.3;  // behind-left: outside a 180 deg sector
  FrontClearance c = frontClearance(s, kPi);
  EXPECT_TRUE(std::isinf(c.nearest));  // range_max reads as no return
  s.ranges[beamAt(-75)] = 0.4;         // ahead-right
  c = frontClearance(s, kPi);
  EXPECT_DOUBLE_EQ(c.nearest, 0.4);
  EXPECT_TRUE(c.left_freer);
  s.ranges[beamAt(30)] = 0.2;
  s.ranges[beamAt(45)] = 0.2;
  c = frontClearance(s, kPi);
  EXPECT_DOUBLE_EQ(c.nearest, 0.2);
  EXPECT_FALSE(c.left_freer);  // the left half now holds the nearer returns
}

Observation withScan(const LaserScan* scan, std::uint64_t tick) {
  Observation o;
  o.tick = tick;
  o.scan = scan;
  return o;
}

WanderController configured(const ParamSet& p, std::uint64_t seed = 7) {
  ControllerContext ctx;
  ctx.period = 0.01;
  ctx.limits = {0.8, 2.0 * 0.8 / 0.44};
  ctx.seed = seed;
  WanderController w;
  w.configure(p, ctx);
  w.reset({});
  return w;
}

TEST(Wander, TurnsAwayFromAWallAheadAndStopsWhenVeryClose) {
  const ParamSet p = defaultParams(WanderParams::schema().specs());
  WanderController w = configured(p);
  LaserScan s = ring(4.0);
  ControlOutput out;
  w.compute(withScan(&s, 0), out);
  EXPECT_DOUBLE_EQ(out.cmd.v, 0.3);  // clear: the walk
  EXPECT_LE(std::abs(out.cmd.omega), 1.0);
  s.ranges[beamAt(-15)] = 0.7;  // a return ahead-right, inside avoid_distance
  w.compute(withScan(&s, 1), out);
  EXPECT_DOUBLE_EQ(out.cmd.v, 0.3);
  EXPECT_DOUBLE_EQ(out.cmd.omega, 1.5);  // to the left, the freer side
  s.ranges[beamAt(0)] = 0.4;             // now very close
  w.compute(withScan(&s, 2), out);
  EXPECT_DOUBLE_EQ(out.cmd.v, 0.0);
  EXPECT_DOUBLE_EQ(out.cmd.omega, 1.5);
  w.compute(withScan(nullptr, 3), out);  // no scan this step: the last one still holds
  EXPECT_DOUBLE_EQ(out.cmd.v, 0.0);
}

TEST(Wander, TheWalkDrawsWithinTheBoundEveryTurnPeriod) {
  const ParamSet p = defaultParams(WanderParams::schema().specs());
  WanderController w = configured(p);
  ControlOutput out;
  double previous = NAN;
  int changes = 0;
  for (std::uint64_t k = 0; k < 1000; ++k) {  // 10 s at 100 Hz, a draw every 1 s
    w.compute(withScan(nullptr, k), out);
    EXPECT_LE(std::abs(out.cmd.omega), 1.0);
    if (k > 0 && out.cmd.omega != previous) {
      ++changes;
      EXPECT_EQ(k % 100, 0u) << k;
    }
    previous = out.cmd.omega;
  }
  EXPECT_EQ(changes, 9);
}

TEST(Wander, SpeedsBeyondTheBodyAreRefusedNamingTheKey) {
  ParamSet p = defaultParams(WanderParams::schema().specs());
  ParamValue v;
  v.number = 0.9;
  p.set("speed", v);
  EXPECT_THROW(
      {
        try {
          configured(p);
        } catch (const ConfigError& e) {
          EXPECT_EQ(e.key(), "speed");
          throw;
        }
      },
      ConfigError);
  p = defaultParams(WanderParams::schema().specs());
  v.number = 3.0;  // 0.3 + 3 * 0.22 = 0.96 m/s on the outer wheel
  p.set("avoid_turn_rate", v);
  EXPECT_THROW(configured(p), ConfigError);
}

}  // namespace
}  // namespace formsim
