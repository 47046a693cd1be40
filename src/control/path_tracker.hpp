// Segment-by-segment path following with the Giovanni law: the target is the end point of the
// current segment and advances when the robot crosses the line through the target that is
// perpendicular to the segment (thesis Figure 2.2). Points may be appended while driving, which
// is how followers build their track from received messages.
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
    target_ = 1;
  }
  void appendPoint(const Vec2& p) { path_.append(p); }
  const Path& path() const { return path_; }

  /// Advances the target past every perpendicular the robot has crossed, and past targets
  /// nearer than `lookahead` m (never past the last point); returns how many.
  std::size_t advance(const Vec2& position, double lookahead = 0.0);
  /// Index of the current target point (>= 1 while a segment exists).
  std::size_t target() const { return target_; }
  /// A segment to drive exists (at least two points and the last not yet crossed).
  bool hasSegment() const { return target_ < path_.size(); }
  /// The robot has crossed the perpendicular through the last point.
  bool passedEnd() const { return path_.size() >= 2 && target_ >= path_.size(); }

  /// Forward speed `speed` (m/s, >= 0) and turn rate u*c toward the current segment; zero
  /// when there is no segment.
  Twist command(const Pose2& pose, double speed, const GiovanniGains& gains) const;

 private:
  Path path_;
  std::size_t target_ = 1;
};

}  // namespace formsim
