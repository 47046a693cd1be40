#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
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

  WheelEncoders enc(EncoderParams{}, p.trueLeftRadius(), p.trueRightRadius(), 1);
  Odometry odo(p, 36271.0, {0, 0, 0});
  for (int k = 0; k < 100; ++k) {
    enc.turn(w.left * 0.1, w.right * 0.1);
    odo.update(enc.leftCount(), enc.rightCount());
  }
  EXPECT_NEAR(odo.pose().theta, 0.0, 1e-12);
  EXPECT_GT(std::abs(truth.y), 0.05);  // the truth bent away
}

TEST(Encoders, QuantiseToTicks) {
  WheelEncoders enc(EncoderParams{}, 0.125, 0.125, 1);
  const double per_tick = 2 * kPi / 36271.0;
  enc.turn(2.5 * per_tick, -0.5 * per_tick);
  EXPECT_EQ(enc.leftCount(), 2);
  EXPECT_EQ(enc.rightCount(), -1);  // floor, like a counter passing a tick edge backwards
}

// The measured travel error of one wheel over `travel` m of rolling, fed in `steps` increments.
double travelError(const EncoderParams& ep, std::uint64_t seed, double travel, int steps) {
  constexpr double kR = 0.125;
  WheelEncoders enc(ep, kR, kR, seed);
  for (int k = 0; k < steps; ++k) enc.turn(travel / steps / kR, travel / steps / kR);
  return static_cast<double>(enc.leftCount()) * 2 * kPi / ep.ticks_per_rev * kR - travel;
}

TEST(Encoders, NoiseIsARandomWalkInDistanceWhateverTheTickSize) {
  // Over 4 m of travel the error's std is noise_density * sqrt(4 m), cut into 40 or 4000
  // increments alike: a per-tick fraction would shrink it tenfold.
  EncoderParams ep;
  ep.noise_density = 0.001;
  ep.ticks_per_rev = 1e9;  // make quantisation negligible
  const int n = 2000;
  for (const int steps : {40, 4000}) {
    double sum = 0, sum2 = 0;
    for (int s = 0; s < n; ++s) {
      const double e = travelError(ep, 100 + static_cast<std::uint64_t>(s), 4.0, steps);
      sum += e;
      sum2 += e * e;
    }
    const double want = 0.001 * 2.0;
    EXPECT_NEAR(sum / n, 0.0, 5 * want / std::sqrt(n)) << steps;
    EXPECT_NEAR(std::sqrt(sum2 / n), want, 4 * want / std::sqrt(2.0 * n)) << steps;
  }
}

TEST(Encoders, SlipsArePerDistanceWhateverTheTickSize) {
  // slip_rate 2 /m, each slip 5 mm losing 30 %: the ground loses 2 * 0.005 * 0.3 = 0.3 % of
  // the travel on average, counted in big or small ticks.
  EncoderParams ep;
  ep.slip_rate = 2.0;
  ep.slip_length = 0.005;
  ep.slip_fraction = 0.3;
  constexpr double kR = 0.125, kTravel = 200.0;
  for (const int steps : {2000, 200000}) {
    WheelEncoders enc(ep, kR, kR, 4);
    double ground = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double rad = kTravel / steps / kR;
      const auto s = enc.turn(rad, rad);
      ASSERT_GE(s.left, 0.7 - 1e-12);
      ASSERT_LE(s.left, 1.0);
      ground += s.left * rad * kR;
    }
    const double lost = kTravel - ground;
    // 400 slips expected: the loss is 0.6 m +- 0.03 m (Poisson count).
    EXPECT_NEAR(lost, 0.6, 5 * 0.0015 * std::sqrt(400.0)) << steps;
  }
}

TEST(Encoders, WithoutNoiseOrSlipTheGroundFollowsTheWheels) {
  WheelEncoders enc(EncoderParams{}, 0.125, 0.125, 3);
  for (int k = 0; k < 100; ++k) {
    const auto s = enc.turn(0.02, -0.01);
    EXPECT_EQ(s.left, 1.0);
    EXPECT_EQ(s.right, 1.0);
  }
}

}  // namespace
}  // namespace formsim
