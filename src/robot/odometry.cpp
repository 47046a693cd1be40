#include "robot/odometry.hpp"

#include <cmath>
#include <numbers>

namespace formsim {

double WheelEncoders::feed(double rad, double& angle, std::int64_t& count) {
  // Noise scales with the increment: a still wheel reads still.
  double measured = rad;
  if (params_.noise > 0.0) measured += params_.noise * std::abs(rad) * rng_.normal();
  double ground = 1.0;
  if (params_.slip_probability > 0.0 && rng_.bernoulli(params_.slip_probability))
    ground = 1.0 - params_.slip_fraction;
  angle += measured;
  count = static_cast<std::int64_t>(
      std::floor(angle * params_.ticks_per_rev / (2.0 * std::numbers::pi)));
  return ground;
}

WheelEncoders::Slip WheelEncoders::turn(double left_rad, double right_rad) {
  Slip s;
  s.left = feed(left_rad, left_angle_, left_count_);
  s.right = feed(right_rad, right_angle_, right_count_);
  return s;
}

Pose2 integrateWheelStep(const Pose2& p, double dd_left, double dd_right, double separation) {
  const double dd = 0.5 * (dd_right + dd_left);
  const double dth = (dd_right - dd_left) / separation;  // (2.9), corrected: / b, not / 2
  const double mid = p.theta + 0.5 * dth;                // (2.10) midpoint
  return {p.x + dd * std::cos(mid), p.y + dd * std::sin(mid), wrapAngle(p.theta + dth)};
}

void Odometry::update(std::int64_t left_count, std::int64_t right_count) {
  const double per_tick = 2.0 * std::numbers::pi * radius_ / ticks_per_rev_;
  const double dl = static_cast<double>(left_count - last_left_) * per_tick;
  const double dr = static_cast<double>(right_count - last_right_) * per_tick;
  last_left_ = left_count;
  last_right_ = right_count;
  pose_ = integrateWheelStep(pose_, dl, dr, separation_);
  distance_ += std::abs(0.5 * (dl + dr));
}

}  // namespace formsim
