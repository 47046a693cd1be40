#include "control/giovanni_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/giovanni_controller.hpp"
#include "control/path_tracker.hpp"

namespace formsim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PolarError, OnTheLineBehindTheTargetIsZeroAngle) {
  const PolarError e = polarError({-1.0, 0.0, 0.0}, {0.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(e.e, 1.0);
  EXPECT_DOUBLE_EQ(e.theta, 0.0);
  EXPECT_DOUBLE_EQ(e.alpha, 0.0);
}

TEST(PolarError, SignsInTheTargetFrame) {
  // Left of the line: the target lies to the right (theta < 0); heading along the segment,
  // alpha = theta, so the law turns right (c < 0).
  const PolarError e = polarError({-1.0, 0.5, 0.0}, {0.0, 0.0}, 0.0);
  EXPECT_LT(e.theta, 0.0);
  EXPECT_DOUBLE_EQ(e.alpha, e.theta);
  EXPECT_LT(giovanniCurvature(e, {}), 0.0);
  // The same situation rotated: the frame is the segment's, not the world's.
  const double r = 1.1;
  const Vec2 p = rotate(Vec2(-1.0, 0.5), r);
  const PolarError er = polarError({p.x(), p.y(), r}, {0.0, 0.0}, r);
  EXPECT_NEAR(er.theta, e.theta, 1e-12);
  EXPECT_NEAR(er.alpha, e.alpha, 1e-12);
}

TEST(GiovanniLaw, CurvatureMatchesCorrectedFormula) {
  const PolarError err{0.8, 0.3, -0.2};
  const GiovanniGains g{2.0, 2.5, 1e-3, 0.0};
  const double expected =
      std::sin(0.3) / 0.8 + 2.0 * (-0.2 / 0.8) * (std::sin(0.3) / 0.3) + 2.5 * 0.3 / 0.8;
  EXPECT_NEAR(giovanniCurvature(err, g), expected, 1e-15);
  // sin(a)/a -> 1 at a = 0: no NaN.
  EXPECT_NEAR(giovanniCurvature({1.0, 0.0, 0.5}, g), 2.0 * 0.5, 1e-15);
}

TEST(GiovanniLaw, LyapunovFunctionDecreasesAlongTheKinematics) {
  // (2.3) with omega = u c: V = (alpha^2 + h theta^2)/2 must have V' = -u beta alpha^2 / e.
  const GiovanniGains g{2.0, 2.5, 1e-9, 0.0};
  const double u = 0.3;
  for (double alpha : {-2.0, -0.5, 0.1, 1.3}) {
    for (double theta : {-1.0, 0.0, 0.7}) {
      const double e = 1.5;
      const double c = giovanniCurvature({e, alpha, theta}, g);
      const double alpha_dot = -u * (c - std::sin(alpha) / e);
      const double theta_dot = u * std::sin(alpha) / e;
      const double v_dot = alpha * alpha_dot + g.h * theta * theta_dot;
      EXPECT_NEAR(v_dot, -u * g.beta * alpha * alpha / e, 1e-12);
    }
  }
}

TEST(GiovanniLaw, IntegratedPointStabilisationConverges) {
  // Unicycle integration toward a target pose: e, alpha and theta all go to 0 from many
  // starts, driving forward only.
  const GiovanniGains g{2.0, 2.5, 1e-3, 0.0};
  for (double start_heading = -kPi; start_heading < kPi; start_heading += kPi / 4) {
    Pose2 p{-2.0, 1.0, start_heading};
    double min_e = 1e9;
    for (int k = 0; k < 20000 && min_e > 0.02; ++k) {
      const PolarError err = polarError(p, {0, 0}, 0.0);
      min_e = std::min(min_e, err.e);
      const double u = 0.3;
      const double w = u * giovanniCurvature(err, g);
      const double dt = 0.001;
      p = {p.x + u * std::cos(p.theta) * dt, p.y + u * std::sin(p.theta) * dt,
           wrapAngle(p.theta + w * dt)};
    }
    EXPECT_LT(min_e, 0.02) << "start heading " << start_heading;
  }
}

TEST(PathTracker, SwitchesWhenThePerpendicularIsCrossed) {
  PathTracker t(Path({{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(t.advance({0.99, 0.3}), 0u);
  EXPECT_EQ(t.target(), 1u);
  EXPECT_EQ(t.passed(), 0u);
  EXPECT_EQ(t.advance({1.0, 0.3}), 1u);
  EXPECT_EQ(t.target(), 2u);
  EXPECT_EQ(t.passed(), 1u);
  EXPECT_FALSE(t.passedEnd());
  t.advance({2.5, 0.0});
  EXPECT_TRUE(t.passedEnd());
  EXPECT_EQ(t.command({2.5, 0, 0}, 0.3, {}).v, 0.0);
}

TEST(PathTracker, LookaheadSkipsNearTargetsButNotTheLast) {
  PathTracker t(Path({{0, 0}, {0.1, 0}, {0.2, 0}, {1.0, 0}}));
  EXPECT_EQ(t.advance({0.0, 0.0}, 0.3), 0u);  // nothing passed: lookahead only steers
  EXPECT_EQ(t.target(), 3u);
  EXPECT_EQ(t.passed(), 0u);
  PathTracker end(Path({{0, 0}, {0.1, 0}}));
  end.advance({0.0, 0.0}, 0.3);
  EXPECT_EQ(end.target(), 1u);
}

// The end-of-path model: within the tolerance of the last point the goal is reached for good, so
// a point appended afterwards (a follower's next formation point) is not driven.
TEST(PathTracker, GoalToleranceEndsThePathForGood) {
  PathTracker off(Path({{0, 0}, {1, 0}}));
  off.advance({0.9, 0.0});
  EXPECT_FALSE(off.passedEnd());  // 0.1 m short, no tolerance: still driving
  EXPECT_TRUE(off.hasSegment());

  PathTracker t(Path({{0, 0}, {1, 0}}));
  t.setGoalTolerance(0.25);
  t.advance({0.74, 0.0});
  EXPECT_FALSE(t.goalReached());  // 0.26 m away
  t.advance({0.8, 0.0});
  EXPECT_TRUE(t.goalReached());
  EXPECT_TRUE(t.passedEnd());
  EXPECT_TRUE(t.reachedFinalEnd());
  EXPECT_EQ(t.command({0.8, 0, 0}, 0.3, {}).v, 0.0);
  t.appendPoint({2, 0});
  t.advance({0.8, 0.0});
  EXPECT_FALSE(t.hasSegment());       // the action has ended: the new point is not driven
  EXPECT_FALSE(t.reachedFinalEnd());  // and the robot stands short of the path's end
  EXPECT_EQ(t.command({0.8, 0, 0}, 0.3, {}).v, 0.0);
  t.setPath(Path({{0, 0}, {1, 0}}));  // a new path is a new goal
  EXPECT_FALSE(t.goalReached());
  EXPECT_TRUE(t.hasSegment());
}

// Wait mode: the robot stops within the tolerance and drives on once the path has grown.
TEST(PathTracker, GoalToleranceInWaitModeHoldsOnlyWhileTheEndIsNear) {
  PathTracker t(Path({{0, 0}, {1, 0}}));
  t.setGoalTolerance(0.25, true);
  t.advance({0.8, 0.0});
  EXPECT_TRUE(t.goalReached());
  EXPECT_FALSE(t.hasSegment());
  EXPECT_TRUE(t.reachedFinalEnd());
  t.appendPoint({2, 0});
  t.advance({0.8, 0.0});
  EXPECT_FALSE(t.goalReached());
  EXPECT_TRUE(t.hasSegment());
  EXPECT_GT(t.command({0.8, 0, 0}, 0.3, {}).v, 0.0);
  t.appendPoint({2.1, 0});  // still not within 0.25 m: driving on
  t.advance({1.9, 0.0});
  EXPECT_TRUE(t.goalReached());
}

TEST(GiovanniParams, ValidatesTheGainConditions) {
  ParamSet p = defaultParams(giovanniParamSpecs());
  EXPECT_NO_THROW(readGiovanniGains(p));
  ParamValue h;
  h.number = 1.0;
  p.set("h", h);
  EXPECT_THROW(readGiovanniGains(p), ConfigError);
  p = defaultParams(giovanniParamSpecs());
  ParamValue beta;
  beta.number = 3.0;  // = h + 1
  p.set("beta", beta);
  try {
    readGiovanniGains(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "beta");
  }
}

}  // namespace
}  // namespace formsim
