// Per-robot path-tracking and odometry metrics, accumulated tick by tick from const views of
// the robot's state.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "metrics/running_stats.hpp"
#include "path/path.hpp"
#include "path/segment_grid.hpp"

namespace formsim {

/// Named scalar metrics of one robot, in a stable (sorted) order.
using MetricMap = std::map<std::string, double>;

class TrackingMetrics {
 public:
  /// `path` may be null (a robot without a known path gets no path metrics).
  explicit TrackingMetrics(const Path* path);

  /// One sample: the pose the controller saw, the true pose, the odometry pose.
  void add(const Pose2& seen, const Pose2& truth, const Pose2& odom);
  /// Adds contact counts: `begun` contact begin events this tick, `touching` whether in contact.
  /// `begun` contacts began this tick, `robots_begun` of them with another robot; the robot
  /// drove `cmd`.
  void addContacts(int begun, int robots_begun, bool touching, double dt);
  void addCommand(const Twist& cmd);

  void write(MetricMap& out, double distance_travelled) const;
  /// Makes room for `ticks` samples, so that add() does not allocate during the run.
  void reserve(std::size_t ticks) {
    if (path_ != nullptr) path_errors_.reserve(ticks);
  }

 private:
  const Path* path_;
  // The whole path's closest point at a cost that does not grow with its length.
  std::optional<SegmentGrid> grid_;
  SegmentGrid::Cursor seen_cursor_, truth_cursor_;
  // The last true position and its projection: with truth localization the pose the
  // controller sees next tick is that very position, so its projection is not searched again.
  Vec2 projected_at_ = Vec2::Zero();
  Path::Projection projected_{};
  bool has_projected_ = false;
  RunningStats tracking_, path_error_;
  std::vector<double> path_errors_;  // m, per tick, for the p95
  Pose2 last_truth_, last_odom_;
  bool has_sample_ = false;
  double collisions_ = 0.0, contact_time_ = 0.0, robot_collisions_ = 0.0;
  double control_effort_ = 0.0;  // sum of |dv| + |domega| between ticks
  std::optional<Twist> last_cmd_;
};

}  // namespace formsim
