#include "control/giovanni_law.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

PolarError polarError(const Pose2& robot, const Vec2& target, double segment_heading) {
  // Robot position in the target frame.
  const Vec2 local = rotate(robot.position() - target, -segment_heading);
  PolarError err;
  err.e = local.norm();
  err.theta = std::atan2(-local.y(), -local.x());
  const double phi = wrapAngle(robot.theta - segment_heading);
  err.alpha = wrapAngle(err.theta - phi);
  return err;
}

double giovanniCurvature(const PolarError& err, const GiovanniGains& gains) {
  const double e = std::max(err.e, gains.min_distance);
  const double a = err.alpha;
  // sin(a)/a -> 1 as a -> 0; below 1e-6 the series' next term is under 1e-13.
  const double sinc = std::abs(a) < 1e-6 ? 1.0 - a * a / 6.0 : std::sin(a) / a;
  return std::sin(a) / e + gains.h * (err.theta / e) * sinc + gains.beta * a / e;
}

}  // namespace formsim
