// The barrier filter on hand-made situations: what passes, what is changed and how little, what
// brakes, and what it forgets.
#include "safety/barrier_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace formsim {
namespace {

using State = FilterOutcome::State;
constexpr double kDt = 0.01;

BarrierFilterParams params() {
  BarrierFilterParams p;
  p.safe_distance = 1.0;
  p.gamma = 100.0;
  p.look_ahead = 0.05;
  return p;
}

// Robot 1 announces `pose` driving `cmd` at tick `sent`.
void announce(BarrierFilter& f, const Pose2& pose, const Twist& cmd, std::uint64_t sent,
              std::size_t from = 1) {
  f.hear(from, f.announcement(pose, cmd), sent);
}

Vec2 ahead(const Pose2& p, double l) {
  return {p.x + l * std::cos(p.theta), p.y + l * std::sin(p.theta)};
}

// The barrier row the filter must keep against a neighbour point q, evaluated at cmd.
double barrierSlack(const Pose2& self, const Vec2& q, const Twist& cmd,
                    const BarrierFilterParams& p, double share = 0.5) {
  const Vec2 e = ahead(self, p.look_ahead) - q;
  const double h = e.squaredNorm() - p.safe_distance * p.safe_distance;
  const Vec2 pdot(std::cos(self.theta) * cmd.v - p.look_ahead * std::sin(self.theta) * cmd.omega,
                  std::sin(self.theta) * cmd.v + p.look_ahead * std::cos(self.theta) * cmd.omega);
  return share * p.gamma * h * h * h + 2.0 * e.dot(pdot);  // >= 0 when kept
}

TEST(BarrierFilter, PassesTheNominalCommandBitForBitWhenFarApart) {
  BarrierFilter f(params(), {}, 2, kDt);
  announce(f, {3.0, 0.0, M_PI}, {0.5, 0.0}, 0);
  const Twist nominal{0.4123456789, -0.3141592653};
  const FilterOutcome o = f.filter({0.0, 0.0, 0.0}, nominal, 1);
  EXPECT_EQ(o.state, State::kPassed);
  EXPECT_EQ(o.neighbours, 1);
  EXPECT_EQ(o.cmd, nominal);
  // Beyond `range`: not even a row.
  BarrierFilter g(params(), {}, 2, kDt);
  announce(g, {30.0, 0.0, M_PI}, {0.5, 0.0}, 0);
  EXPECT_EQ(g.filter({0.0, 0.0, 0.0}, nominal, 1).neighbours, 0);
}

TEST(BarrierFilter, SlowsAHeadOnApproachJustEnough) {
  const BarrierFilterParams p = params();
  BarrierFilter f(p, {}, 2, kDt);
  const Pose2 self{0.0, 0.0, 0.0};
  const Pose2 other{1.15, 0.02, M_PI};
  announce(f, other, {0.0, 0.0}, 5);
  const Twist nominal{0.5, 0.1};
  const FilterOutcome o = f.filter(self, nominal, 5);
  ASSERT_EQ(o.state, State::kModified);
  const Vec2 q = ahead(other, p.look_ahead);
  EXPECT_GE(barrierSlack(self, q, o.cmd, p), -1e-9);
  EXPECT_LT(o.cmd.v, nominal.v);
  // Minimal: no command within the wheel limits that keeps the barrier is closer to the nominal
  // in the point's velocity (a grid of (v, omega)).
  const auto cost = [&](const Twist& c) {
    return std::pow(c.v - nominal.v, 2) + std::pow(p.look_ahead * (c.omega - nominal.omega), 2);
  };
  const FilterLimits lim;
  const double best = cost(o.cmd);
  for (int i = -80; i <= 80; ++i)
    for (int j = -100; j <= 100; ++j) {
      const Twist c{0.01 * i, 0.04 * j};
      if (std::abs(c.v + lim.half_wheelbase * c.omega) > lim.wheel_speed ||
          std::abs(c.v - lim.half_wheelbase * c.omega) > lim.wheel_speed)
        continue;
      if (barrierSlack(self, q, c, p) < 0.0) continue;
      ASSERT_GE(cost(c), best - 1e-12) << c.v << " " << c.omega;
    }
}

TEST(BarrierFilter, TheLinearClassKFunctionBoundsTheApproachRate) {
  BarrierFilterParams lin = params();
  lin.class_k = "linear";
  lin.gamma = 1.0;
  BarrierFilter f(lin, {}, 2, kDt);
  announce(f, {2.0, 0.0, M_PI}, {0.0, 0.0}, 0);
  // Points 1.9 m apart, h = 1.9^2 - 1 = 2.61: 2 * 1.9 v <= 0.5 * 2.61 -> v <= 0.343.
  const FilterOutcome o = f.filter({0.0, 0.0, 0.0}, {0.6, 0.0}, 0);
  ASSERT_EQ(o.state, State::kModified);
  EXPECT_NEAR(o.cmd.v, 0.5 * (1.9 * 1.9 - 1.0) / (2.0 * 1.9), 1e-9);
  EXPECT_NEAR(o.cmd.omega, 0.0, 1e-9);
}

TEST(BarrierFilter, BrakesWhenBoxedInAndKeepsTheWheelLimits) {
  BarrierFilter f(params(), {}, 3, kDt);
  // Inside D_s ahead and behind: moving away from one approaches the other.
  announce(f, {0.85, 0.0, 0.0}, {0.0, 0.0}, 0, 1);
  announce(f, {-0.85, 0.0, 0.0}, {0.0, 0.0}, 0, 2);
  const FilterOutcome o = f.filter({0.0, 0.0, 0.0}, {0.3, 0.0}, 0);
  EXPECT_EQ(o.state, State::kBraked);
  EXPECT_EQ(o.cmd, (Twist{0.0, 0.0}));
  // Inside D_s on one side only: it backs off, within the wheels' limits.
  BarrierFilter g(params(), {0.2, 0.22}, 2, kDt);
  announce(g, {0.93, 0.0, 0.0}, {0.0, 0.0}, 0);
  const FilterOutcome b = g.filter({0.0, 0.0, 0.0}, {0.3, 0.0}, 0);
  ASSERT_EQ(b.state, State::kModified);
  EXPECT_LT(b.cmd.v, 0.0);
  EXPECT_LE(std::abs(b.cmd.v) + 0.22 * std::abs(b.cmd.omega), 0.2 + 1e-12);
}

TEST(BarrierFilter, MaxReverseLimitsBackingWithOrWithoutNeighbours) {
  BarrierFilterParams p = params();
  p.max_reverse = 0.0;
  // Nobody near: a reversing command is stopped, a forward one passes bit for bit.
  BarrierFilter f(p, {}, 2, kDt);
  FilterOutcome o = f.filter({0.0, 0.0, 0.0}, {-0.3, 0.4}, 0);
  EXPECT_EQ(o.state, State::kModified);
  EXPECT_NEAR(o.cmd.v, 0.0, 1e-12);
  EXPECT_NEAR(o.cmd.omega, 0.4, 1e-9);  // turning in place stays allowed
  o = f.filter({0.0, 0.0, 0.0}, {0.3, 0.1}, 0);
  EXPECT_EQ(o.state, State::kPassed);
  EXPECT_EQ(o.cmd, (Twist{0.3, 0.1}));
  // Inside D_s on one side, where the unlimited filter backs off: it may not, and it brakes
  // rather than drive on into the neighbour.
  BarrierFilter g(p, {0.2, 0.22}, 2, kDt);
  announce(g, {0.93, 0.0, 0.0}, {0.0, 0.0}, 0);
  o = g.filter({0.0, 0.0, 0.0}, {0.3, 0.0}, 0);
  EXPECT_GE(o.cmd.v, -1e-12);
  EXPECT_LE(o.cmd.v, 1e-12);
  // A limit of 0.1 m/s lets it back off that fast and no faster.
  p.max_reverse = 0.1;
  BarrierFilter h(p, {0.2, 0.22}, 2, kDt);
  announce(h, {0.93, 0.0, 0.0}, {0.0, 0.0}, 0);
  o = h.filter({0.0, 0.0, 0.0}, {0.3, 0.0}, 0);
  EXPECT_GE(o.cmd.v, -0.1 - 1e-12);
  EXPECT_LT(o.cmd.v, 0.0);
}

TEST(BarrierFilter, ForgetsAnnouncementsAfterTheTimeoutAndKeepsTheNewest) {
  BarrierFilterParams p = params();
  p.neighbour_timeout = 0.2;  // 20 ticks
  BarrierFilter f(p, {}, 2, kDt);
  announce(f, {1.1, 0.0, M_PI}, {0.0, 0.0}, 100);
  announce(f, {9.0, 0.0, M_PI}, {0.0, 0.0}, 90);  // older, arriving late: ignored
  const Twist nominal{0.5, 0.0};
  EXPECT_EQ(f.filter({0.0, 0.0, 0.0}, nominal, 120).state, State::kModified);
  const FilterOutcome late = f.filter({0.0, 0.0, 0.0}, nominal, 121);
  EXPECT_EQ(late.state, State::kPassed);
  EXPECT_EQ(late.neighbours, 0);
}

TEST(BarrierFilter, CarriesAnAnnouncementForwardOverItsAge) {
  BarrierFilterParams p = params();
  BarrierFilter with(p, {}, 2, kDt);
  p.predict = false;
  BarrierFilter without(p, {}, 2, kDt);
  // Sent 0.3 s ago 1.25 m ahead, driving at us at 0.5 m/s: 0.15 m nearer now.
  for (BarrierFilter* f : {&with, &without}) announce(*f, {1.25, 0.0, M_PI}, {0.5, 0.0}, 0);
  const Twist nominal{0.5, 0.0};
  // Predicted 1.10 m away (points 1.0 m apart: on the boundary) versus announced 1.25 m.
  const FilterOutcome a = with.filter({0.0, 0.0, 0.0}, nominal, 30);
  const FilterOutcome b = without.filter({0.0, 0.0, 0.0}, nominal, 30);
  ASSERT_EQ(a.state, State::kModified);
  EXPECT_LT(a.cmd.v, 0.01);
  EXPECT_GT(b.cmd.v, a.cmd.v + 0.05);
}

TEST(BarrierFilter, LaserReturnsAreStaticObstacles) {
  BarrierFilterParams p = params();
  p.use_laser = true;
  p.obstacle_distance = 0.5;
  BarrierFilter f(p, {}, 1, kDt);
  LaserScan scan;
  scan.angle_min = -M_PI / 2;
  scan.angle_increment = M_PI / 180;
  scan.range_max = 10.0;
  scan.ranges.assign(181, 10.0);
  const Twist nominal{0.5, 0.0};
  // No return in range: nothing to avoid.
  EXPECT_EQ(f.filter({0.0, 0.0, 0.0}, nominal, 0, &scan, {0.2, 0.0, 0.0}).state, State::kPassed);
  // A wall 0.4 m ahead of the sensor (0.55 m ahead of the point): forward motion is cut.
  for (int i = 80; i <= 100; ++i) scan.ranges[static_cast<std::size_t>(i)] = 0.4;
  const FilterOutcome o = f.filter({0.0, 0.0, 0.0}, nominal, 0, &scan, {0.2, 0.0, 0.0});
  ASSERT_EQ(o.state, State::kModified);
  EXPECT_GE(o.obstacles, 1);
  EXPECT_LE(o.obstacles, p.laser_sectors);
  // The cubic condition at h = 0.55^2 - 0.5^2 = 0.0525: 2 * 0.55 v <= 100 * h^3.
  EXPECT_LT(o.cmd.v, 100.0 * std::pow(0.0525, 3) / 1.1 + 1e-9);
}

}  // namespace
}  // namespace formsim
