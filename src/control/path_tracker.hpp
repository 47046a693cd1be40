// Segment-by-segment path following with the Giovanni law. Segment k runs from point k to
// point k+1; the robot has passed point k+1 when it crosses the line through it perpendicular to
// segment k (thesis Figure 2.2). The steering target is the next unpassed point, or a point
// further on while that one is nearer than a lookahead distance. Points may be appended while
// driving, which is how followers build their track from received messages.
//
// Optional end-of-path model (docs/controllers.md, "End of path"): with a goal tolerance the
// last point also counts as reached once the robot is within that distance of it, as ROS path
// followers' goal checkers decide (nav2's xy_goal_tolerance, 0.25 m by default). Either the goal
// is then reached for good, as a finished navigation action is (points appended later are not
// driven), or, in wait mode, the robot only stops there until appended points move the last
// point beyond the tolerance (as when each received point is sent as a new goal).
#pragma once

#include <cstddef>

#include "control/giovanni_law.hpp"
#include "path/path.hpp"

namespace formsim {

class PathTracker {
 public:
  PathTracker() = default;
  explicit PathTracker(Path path) : path_(std::move(path)) {}

  void setPath(Path path) {
    path_ = std::move(path);
    passed_ = 0;
    target_ = 1;
    goal_reached_ = false;
  }
  /// m; 0 (the default) = off: the end is reached only by passing the last point. `wait`: a
  /// reached goal holds only while the last point stays within the tolerance.
  void setGoalTolerance(double m, bool wait = false) {
    goal_tolerance_ = m;
    goal_wait_ = wait;
  }
  void appendPoint(const Vec2& p) { path_.append(p); }
  /// Room for n track points, so that appending them does not allocate.
  void reserve(std::size_t n) { path_.reserve(n); }
  /// Keeps the first `n` points (n > passed(): a passed point is never removed), so a follower
  /// can rebuild the part of its track still ahead when a late point arrives. The steering target
  /// falls back to the next unpassed point; advance() moves it on again.
  void truncate(std::size_t n);
  const Path& path() const { return path_; }

  /// Marks every point whose perpendicular the robot has crossed as passed, then moves the
  /// steering target past points nearer than `lookahead` m (never past the last point), then
  /// checks the goal tolerance against the last point.
  /// Returns how many points were newly passed (> 0 means a new segment began).
  std::size_t advance(const Vec2& position, double lookahead = 0.0);
  /// Index of the last point passed (0 at the start: the first point counts as passed).
  std::size_t passed() const { return passed_; }
  /// Index of the steering target (> passed() while a segment exists).
  std::size_t target() const { return target_; }
  /// A segment to drive exists (the last point is not yet passed, no goal was reached).
  bool hasSegment() const { return !goal_reached_ && passed_ + 1 < path_.size(); }
  /// The robot has passed the last point of a path of at least two points, or came within the
  /// goal tolerance of the last point it had then.
  bool passedEnd() const {
    return goal_reached_ || (path_.size() >= 2 && passed_ + 1 >= path_.size());
  }
  /// The goal tolerance ended the path (and when it did, the path had goalSize() points).
  bool goalReached() const { return goal_reached_; }
  std::size_t goalSize() const { return goal_size_; }
  /// The end reached is the end of the path as it is now: not a goal reached while points
  /// were still to come.
  bool reachedFinalEnd() const {
    return passedEnd() && (!goal_reached_ || goal_size_ == path_.size());
  }

  /// Forward speed `speed` (m/s, >= 0) and turn rate u*c toward the steering target; zero
  /// when no segment is left.
  Twist command(const Pose2& pose, double speed, const GiovanniGains& gains) const;

 private:
  Path path_;
  std::size_t passed_ = 0;
  std::size_t target_ = 1;
  double goal_tolerance_ = 0.0;
  bool goal_wait_ = false;
  bool goal_reached_ = false;
  std::size_t goal_size_ = 0;
};

}  // namespace formsim
