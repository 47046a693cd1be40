// The baseline formation laws (control/formation_law.hpp) against the rates they promise,
// by finite differences of the closed loop's kinematics.
#include "control/formation_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/formation_peers.hpp"

namespace formsim {
namespace {

// The off-axis point's velocity under a unicycle twist: the map offAxisCommand inverts.
Vec2 pointVelocity(const Pose2& p, double d, const Twist& t) {
  const Vec2 h = p.heading();
  return t.v * h + t.omega * d * Vec2(-h.y(), h.x());
}

TEST(OffAxis, CommandInvertsThePointsKinematics) {
  const Pose2 p{1.0, -2.0, 0.7};
  for (const Vec2& u : {Vec2(0.3, 0.1), Vec2(-0.2, 0.5), Vec2(0.0, -0.4)}) {
    const Twist t = offAxisCommand(p, 0.25, u);
    EXPECT_NEAR((pointVelocity(p, 0.25, t) - u).norm(), 0.0, 1e-12);
  }
}

TEST(Saturate, ClipsBothComponents) {
  const Twist t = saturate({1.2, -4.0}, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(t.v, 0.5);
  EXPECT_DOUBLE_EQ(t.omega, -2.0);
}

TEST(SeparationBearing, GivesTheCommandedRatesOfLAndPsi) {
  // The leader turning and moving; the point moved by u for a short eps: l and psi change at
  // k_l (l_d - l) and k_psi (psi_d - psi).
  const PeerMotion leader{{0.5, 0.2, 0.4}, 0.3, 0.2};
  const SeparationBearingGains g{1.0, 2.5, 0.8, 1.3};
  const Vec2 p(-0.9, 0.9);
  const Vec2 u = separationBearingVelocity(leader, p, g);
  const double eps = 1e-6;
  const Pose2 moved = driveArc(leader.pose, leader.v, leader.omega, eps);
  const SeparationBearing a = separationBearing(leader.pose, p);
  const SeparationBearing b = separationBearing(moved, p + eps * u);
  EXPECT_NEAR((b.l - a.l) / eps, g.k_l * (g.l_target - a.l), 1e-5);
  EXPECT_NEAR(wrapAngle(b.psi - a.psi) / eps, g.k_psi * wrapAngle(g.psi_target - a.psi), 1e-5);
}

TEST(SeparationBearing, BearingIsMeasuredFromTheLeadersHeading) {
  const SeparationBearing s = separationBearing({0.0, 0.0, 0.5 * std::numbers::pi}, {0.0, -2.0});
  EXPECT_NEAR(s.l, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(s.psi), std::numbers::pi, 1e-12);  // straight behind
}

TEST(SeparationSeparation, GivesTheCommandedRatesOfBothDistances) {
  const PeerMotion first{{0.0, 1.0, 0.0}, 0.3, 0.1}, second{{0.0, -1.0, 0.2}, 0.25, -0.1};
  const SeparationSeparationGains g{1.5, 2.0, 0.7, 1.1};
  const Vec2 p(-1.2, 0.3);
  const std::optional<Vec2> u = separationSeparationVelocity(first, second, p, g, 0.1);
  ASSERT_TRUE(u);
  const double eps = 1e-6;
  auto dist = [](const Pose2& a, const Vec2& q) { return (q - a.position()).norm(); };
  const Pose2 f = driveArc(first.pose, first.v, first.omega, eps);
  const Pose2 s = driveArc(second.pose, second.v, second.omega, eps);
  const double l1 = dist(first.pose, p), l2 = dist(second.pose, p);
  EXPECT_NEAR((dist(f, p + eps * *u) - l1) / eps, g.k1 * (g.l1_target - l1), 1e-5);
  EXPECT_NEAR((dist(s, p + eps * *u) - l2) / eps, g.k2 * (g.l2_target - l2), 1e-5);
}

TEST(SeparationSeparation, RefusesThreePointsInLine) {
  const PeerMotion first{{0.0, 0.0, 0.0}}, second{{1.0, 0.0, 0.0}};
  EXPECT_FALSE(separationSeparationVelocity(first, second, {-1.0, 0.01}, {}, 0.1));
}

TEST(BodyPoint, MovesWithTheRigidBody) {
  const PeerMotion body{{1.0, 1.0, 0.3}, 0.4, 0.5};
  const Vec2 place(-1.0, 2.0);
  const double eps = 1e-6;
  const Pose2 moved = driveArc(body.pose, body.v, body.omega, eps);
  const Vec2 a = body.pose.position() + rotate(place, body.pose.theta);
  const Vec2 b = moved.position() + rotate(place, moved.theta);
  EXPECT_NEAR(((b - a) / eps - bodyPointVelocity(body, place)).norm(), 0.0, 1e-5);
}

TEST(Tracking, OnTheReferenceDrivesItsVelocityAndCorrectsErrors) {
  const Pose2 ref{2.0, 1.0, 0.4};
  const Twist on = trackingCommand(ref, ref, 0.3, 0.1, {});
  EXPECT_NEAR(on.v, 0.3, 1e-12);
  EXPECT_NEAR(on.omega, 0.1, 1e-12);
  // Behind the reference: faster; the reference to its left: turn left.
  const Twist behind = trackingCommand({1.5, 1.0, 0.0}, {2.0, 1.0, 0.0}, 0.3, 0.0, {});
  EXPECT_GT(behind.v, 0.3);
  const Twist right = trackingCommand({2.0, 0.5, 0.0}, {2.0, 1.0, 0.0}, 0.3, 0.0, {});
  EXPECT_GT(right.omega, 0.0);
}

TEST(PeerTracker, EstimatesTheVelocityOfAnArcAndIgnoresLateMessages) {
  const double dt = 0.01;
  const Pose2 a{0.0, 0.0, 0.2};
  const Pose2 b = driveArc(a, 0.3, 0.4, 0.1);
  PeerTracker t;
  t.receive(a, 100, dt);
  t.receive(b, 110, dt);
  t.receive({9.0, 9.0, 0.0}, 105, dt);  // sent before b, arrives after it: ignored
  const PeerMotion m = t.motion(110, dt, false);
  EXPECT_NEAR(m.v, 0.3, 1e-4);
  EXPECT_NEAR(m.omega, 0.4, 1e-9);
  EXPECT_EQ(m.pose, b);
  // Extrapolated 5 ticks on along the same arc.
  const Pose2 later = t.motion(115, dt, true).pose;
  const Pose2 expected = driveArc(b, 0.3, 0.4, 0.05);
  EXPECT_NEAR(later.x, expected.x, 1e-5);
  EXPECT_NEAR(later.y, expected.y, 1e-5);
}

TEST(RobotNames, ChecksEveryNameAgainstTheScenario) {
  ControllerContext ctx;
  ctx.robot = "me";
  ctx.robot_exists = [](const std::string& n) { return n == "me" || n == "a" || n == "b"; };
  auto with = [](const std::string& text) {
    ParamSet p("s.yaml", "robots.me.controller");
    ParamValue v;
    v.type = ParamType::kString;
    v.text = text;
    v.line = 7;
    p.set("neighbours", v);
    return p;
  };
  EXPECT_EQ(robotNames(with("a, b"), "neighbours", ctx, false),
            (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(robotNames(with("b a"), "neighbours", ctx, false),
            (std::vector<std::string>{"b", "a"}));
  for (const char* bad : {"a, ghost", "me", "a a", ""}) {
    try {
      robotNames(with(bad), "neighbours", ctx, false);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("s.yaml:7"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("robots.me.controller.neighbours"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(robotNames(with(""), "neighbours", ctx, true).empty());
}

}  // namespace
}  // namespace formsim
