#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/odometry.hpp"
#include "robot/volksbot.hpp"

namespace formsim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Volksbot, DefaultsAreTheRealRobot) {
  const VolksbotParams p;
  EXPECT_DOUBLE_EQ(p.wheel_radius, 0.125);
  EXPECT_DOUBLE_EQ(p.wheel_separation, 0.44);
  EXPECT_DOUBLE_EQ(EncoderParams{}.ticks_per_rev, 36271.0);
}

TEST(Volksbot, UmbmarkRadiiKeepTheMeanAndRatio) {
  VolksbotParams p;
  p.e_d = 1.01;
  EXPECT_NEAR(p.trueRightRadius() / p.trueLeftRadius(), 1.01, 1e-12);
  EXPECT_NEAR(0.5 * (p.trueRightRadius() + p.trueLeftRadius()), p.wheel_radius, 1e-12);
}

TEST(Volksbot, SaturationKeepsCurvatureAndAccelerationIsLimited) {
  const VolksbotParams p;
  const Twist cmd{0.5, 5.0};
  const WheelSpeeds w = wheelTargets(cmd, p);
  EXPECT_NEAR(std::max(std::abs(w.left), std::abs(w.right)), p.max_wheel_speed, 1e-12);
  const Twist out = trueBodyTwist(w, p);
  EXPECT_NEAR(out.omega / out.v, cmd.omega / cmd.v, 1e-12);
  const WheelSpeeds step = limitAcceleration({5.0, -5.0}, {0.0, 0.0}, 0.01, p);
  EXPECT_NEAR(step.left, p.max_wheel_accel * 0.01, 1e-15);
  EXPECT_NEAR(step.right, -p.max_wheel_accel * 0.01, 1e-15);
}

TEST(Odometry, StraightLineFromEqualCounts) {
  const VolksbotParams p;
  Odometry odo(p, 36271.0, {1.0, 2.0, kPi / 6});
  odo.update(36271, 36271);  // one wheel revolution
  const double d = 2 * kPi * p.wheel_radius;
  EXPECT_NEAR(odo.pose().x, 1.0 + d * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(odo.pose().y, 2.0 + d * std::sin(kPi / 6), 1e-12);
  EXPECT_NEAR(odo.pose().theta, kPi / 6, 1e-15);
  EXPECT_NEAR(odo.distance(), d, 1e-12);
}

TEST(Odometry, CircleOfKnownRadius) {
  // Constant wheel increments: (2.9) with dtheta = (dr - dl) / b drives a circle of radius
  // R = b/2 (dr + dl)/(dr - dl) and returns to the start after 2 pi.
  const double b = 0.44, R = 1.5, dth = 2 * kPi / 2000;
  const double dl = (R - b / 2) * dth, dr = (R + b / 2) * dth;
  Pose2 p{0, 0, 0};
  const Vec2 center(0, R);
  for (int k = 0; k < 2000; ++k) {
    p = integrateWheelStep(p, dl, dr, b);
    // Midpoint integration moves along chords: the points lie on a circle of radius
    // R / sinc(dth/2), within 1e-6 relative here.
    EXPECT_NEAR((p.position() - center).norm(), R, R * 1e-6);
  }
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_NEAR(wrapAngle(p.theta), 0.0, 1e-9);
}

TEST(Odometry, WheelRadiusErrorBendsAStraightCommandIntoTheClosedFormArc) {
  // UMBmark E_d: equal wheel speeds with true radii r_L != r_R drive an arc of radius
  // R = b_true/2 (r_R + r_L)/(r_R - r_L), while nominal odometry believes it goes straight.
  VolksbotParams p;
  p.e_d = 1.01;
  const WheelSpeeds w{2.0, 2.0};
  const Twist t = trueBodyTwist(w, p);
  const double rl = p.trueLeftRadius(), rr = p.trueRightRadius();
  EXPECT_NEAR(t.v / t.omega, p.trueSeparation() / 2 * (rr + rl) / (rr - rl), 1e-9);

  // Integrate the truth for 10 s and compare with the arc's closed-form end point.
  Pose2 truth{0, 0, 0};
  const double dt = 0.001;
  for (int k = 0; k < 10000; ++k) {
    const double dl = w.left * rl * dt, dr = w.right * rr * dt;
    truth = integrateWheelStep(truth, dl, dr, p.trueSeparation());
  }
  const double R = t.v / t.omega, phi = t.omega * 10.0;
  EXPECT_NEAR(truth.x, R * std::sin(phi), 1e-6);
  EXPECT_NEAR(truth.y, R * (1 - std::cos(phi)), 1e-6);

  WheelEncoders enc(EncoderParams{}, 1);
  Odometry odo(p, 36271.0, {0, 0, 0});
  for (int k = 0; k < 100; ++k) {
    enc.turn(w.left * 0.1, w.right * 0.1);
    odo.update(enc.leftCount(), enc.rightCount());
  }
  EXPECT_NEAR(odo.pose().theta, 0.0, 1e-12);
  EXPECT_GT(std::abs(truth.y), 0.05);  // the truth bent away
}

TEST(Encoders, QuantiseToTicks) {
  WheelEncoders enc(EncoderParams{}, 1);
  const double per_tick = 2 * kPi / 36271.0;
  enc.turn(2.5 * per_tick, -0.5 * per_tick);
  EXPECT_EQ(enc.leftCount(), 2);
  EXPECT_EQ(enc.rightCount(), -1);  // floor, like a counter passing a tick edge backwards
}

TEST(Encoders, NoiseIsUnbiasedWithTheConfiguredSpread) {
  EncoderParams ep;
  ep.noise = 0.05;
  ep.ticks_per_rev = 1e9;  // make quantisation negligible
  const int n = 20000;
  double sum = 0, sum2 = 0;
  WheelEncoders enc(ep, 9);
  std::int64_t last = 0;
  for (int k = 0; k < n; ++k) {
    enc.turn(1.0, 1.0);
    const double measured = static_cast<double>(enc.leftCount() - last) * 2 * kPi / 1e9;
    last = enc.leftCount();
    sum += measured - 1.0;
    sum2 += (measured - 1.0) * (measured - 1.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.002);
}

TEST(Encoders, SlipIsDrawnWithItsProbability) {
  EncoderParams ep;
  ep.slip_probability = 0.1;
  ep.slip_fraction = 0.3;
  WheelEncoders enc(ep, 4);
  int slips = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto s = enc.turn(0.01, 0.01);
    if (s.left < 1.0) {
      ++slips;
      EXPECT_DOUBLE_EQ(s.left, 0.7);
    }
  }
  EXPECT_NEAR(slips, 0.1 * n, 5 * std::sqrt(n * 0.1 * 0.9));
}

}  // namespace
}  // namespace formsim
