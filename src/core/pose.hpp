// Small geometric value types shared by every subsystem.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace formsim {

/// A point or vector in the world plane, metres.
using Vec2 = Eigen::Vector2d;

/// Wraps an angle to [-pi, pi).
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Most angles are at most one turn out of range: two compares instead of an fmod call.
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;
  if (a >= std::numbers::pi && a < 3.0 * std::numbers::pi) {
    const double w = a - kTwoPi;
    return w < std::numbers::pi ? w : -std::numbers::pi;
  }
  if (a < -std::numbers::pi && a >= -3.0 * std::numbers::pi) {
    const double w = a + kTwoPi;
    return w < std::numbers::pi ? w : -std::numbers::pi;  // rounding can land on +pi
  }
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

/// A planar pose: position in metres, heading in radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
  Vec2 heading() const { return {std::cos(theta), std::sin(theta)}; }
  bool operator==(const Pose2&) const = default;
};

/// A body-frame velocity command of a differential-drive robot.
struct Twist {
  double v = 0.0;      ///< forward speed, m/s
  double omega = 0.0;  ///< turn rate, rad/s (counter-clockwise positive)
  bool operator==(const Twist&) const = default;
};

/// Rotates a vector by an angle (radians).
inline Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace formsim
