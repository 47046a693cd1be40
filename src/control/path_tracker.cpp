#include "control/path_tracker.hpp"

#include <algorithm>

namespace formsim {

std::size_t PathTracker::advance(const Vec2& position, double lookahead) {
  std::size_t n = 0;
  // Crossing the perpendicular through point passed_+1 of segment passed_ passes that point.
  while (passed_ + 1 < path_.size()) {
    const Vec2 a = path_[passed_], b = path_[passed_ + 1];
    if ((position - b).dot(b - a) < 0.0) break;
    ++passed_;
    ++n;
  }
  target_ = std::max(target_, passed_ + 1);
  while (target_ + 1 < path_.size() && (path_[target_] - position).norm() < lookahead) ++target_;
  if (goal_tolerance_ > 0.0 && path_.size() >= 2 && (!goal_reached_ || goal_wait_)) {
    goal_reached_ = (position - path_[path_.size() - 1]).norm() < goal_tolerance_;
    goal_size_ = path_.size();
  }
  return n;
}

void PathTracker::truncate(std::size_t n) {
  if (n >= path_.size()) return;
  const std::vector<Vec2>& pts = path_.points();
  path_ = Path(std::vector<Vec2>(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(n)));
  target_ = passed_ + 1;
}

Twist PathTracker::command(const Pose2& pose, double speed, const GiovanniGains& gains) const {
  if (!hasSegment() || target_ >= path_.size()) return {};
  const PolarError err = polarError(pose, path_[target_], path_.segmentHeading(target_ - 1));
  return {speed, speed * giovanniCurvature(err, gains)};
}

}  // namespace formsim
