#include "control/path_tracker.hpp"

namespace formsim {

std::size_t PathTracker::advance(const Vec2& position, double lookahead) {
  std::size_t n = 0;
  while (hasSegment()) {
    const Vec2 a = path_[target_ - 1], b = path_[target_];
    // Crossed the perpendicular through b: the robot is beyond b along the segment direction.
    const bool crossed = (position - b).dot(b - a) >= 0.0;
    const bool too_near = target_ + 1 < path_.size() && (b - position).norm() < lookahead;
    if (!crossed && !too_near) break;
    ++target_;
    ++n;
  }
  return n;
}

Twist PathTracker::command(const Pose2& pose, double speed, const GiovanniGains& gains) const {
  if (!hasSegment()) return {};
  const PolarError err =
      polarError(pose, path_[target_], path_.segmentHeading(target_ - 1));
  return {speed, speed * giovanniCurvature(err, gains)};
}

}  // namespace formsim
