#include "robot/odometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace formsim {

WheelEncoders::WheelEncoders(const EncoderParams& p, double left_radius, double right_radius,
                             std::uint64_t seed)
    : params_(p), rng_(seed) {
  left_.radius = left_radius;
  right_.radius = right_radius;
  // The first slip of each wheel is drawn now, left before right: the stream's use depends on
  // the slips met, never on how the travel is cut into ticks.
  left_.to_next_slip = exponentialTravel();
  right_.to_next_slip = exponentialTravel();
}

double WheelEncoders::exponentialTravel() {
  if (params_.slip_rate <= 0.0) return std::numeric_limits<double>::infinity();
  return -std::log1p(-rng_.uniform()) / params_.slip_rate;
}

double WheelEncoders::feed(double rad, Wheel& w) {
  const double travel = std::abs(rad) * w.radius;  // m
  // Noise as a random walk in distance: variance noise_density^2 per metre, so a tick's share
  // shrinks with its travel and the sum over a path does not depend on the tick rate. A still
  // wheel reads still.
  double measured = rad;
  if (params_.noise_density > 0.0 && travel > 0.0)
    measured += params_.noise_density * std::sqrt(travel) / w.radius * rng_.normal();
  // Walk the tick's travel through the slip process exactly: the part of it inside slips loses
  // slip_fraction to the ground, wherever the tick boundaries fall.
  double lost = 0.0;
  for (double left = travel; left > 0.0;) {
    if (w.slipping > 0.0) {
      const double take = std::min(left, w.slipping);
      lost += take;
      w.slipping -= take;
      left -= take;
    } else {
      const double take = std::min(left, w.to_next_slip);
      w.to_next_slip -= take;
      left -= take;
      if (w.to_next_slip <= 0.0) {
        w.slipping = params_.slip_length;
        w.to_next_slip = exponentialTravel();
      }
    }
  }
  w.angle += measured;
  w.count = static_cast<std::int64_t>(
      std::floor(w.angle * params_.ticks_per_rev / (2.0 * std::numbers::pi)));
  return travel > 0.0 ? 1.0 - params_.slip_fraction * lost / travel : 1.0;
}

WheelEncoders::Slip WheelEncoders::turn(double left_rad, double right_rad) {
  Slip s;
  s.left = feed(left_rad, left_);
  s.right = feed(right_rad, right_);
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
