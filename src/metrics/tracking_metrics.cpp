#include "metrics/tracking_metrics.hpp"

#include <cmath>
#include <cstring>

#include "metrics/percentile.hpp"

namespace formsim {

TrackingMetrics::TrackingMetrics(const Path* path) : path_(path) {
  if (path_ != nullptr && !path_->empty()) grid_.emplace(*path_);
}

void TrackingMetrics::add(const Pose2& seen, const Pose2& truth, const Pose2& odom) {
  // Cross-track error: distance to the nearest point of the whole path (on the Eight's crossing
  // either branch is "on the path").
  if (path_ != nullptr && !path_->empty()) {
    // Same bits, same answer.
    const bool again = has_projected_ && std::memcmp(seen.position().data(), projected_at_.data(),
                                                     2 * sizeof(double)) == 0;
    // Each search starts from its own last one: the robot moved a few mm since.
    const Path::Projection a = again ? projected_ : grid_->project(seen.position(), seen_cursor_);
    const Path::Projection b = grid_->project(truth.position(), truth_cursor_);
    projected_at_ = truth.position();
    projected_ = b;
    has_projected_ = true;
    tracking_.add(a.distance);
    path_error_.add(b.distance);
    path_errors_.push_back(b.distance);
  }
  last_truth_ = truth;
  last_odom_ = odom;
  has_sample_ = true;
}

void TrackingMetrics::addContacts(int begun, int robots_begun, bool touching, double dt) {
  collisions_ += begun;
  robot_collisions_ += robots_begun;
  if (touching) contact_time_ += dt;
}

// The integral of |dv/dt| + |domega/dt| over the run, for piecewise-constant commands: how much
// the controller made the robot accelerate and turn (issue 24's control effort).
void TrackingMetrics::addCommand(const Twist& cmd) {
  if (last_cmd_)
    control_effort_ += std::abs(cmd.v - last_cmd_->v) + std::abs(cmd.omega - last_cmd_->omega);
  last_cmd_ = cmd;
}

void TrackingMetrics::write(MetricMap& out, double distance_travelled) const {
  if (path_ != nullptr) {
    out["tracking_error_rms"] = tracking_.rms();
    out["tracking_error_max"] = tracking_.max();
    out["path_error_rms"] = path_error_.rms();
    out["path_error_max"] = path_error_.max();
    out["path_error_p95"] = nearestRankPercentile(path_errors_, 0.95);
  }
  if (has_sample_)
    out["odometry_error_final"] = (last_odom_.position() - last_truth_.position()).norm();
  out["distance_travelled"] = distance_travelled;
  out["collisions"] = collisions_;
  out["contact_time"] = contact_time_;
  out["robot_collisions"] = robot_collisions_;
  out["control_effort"] = control_effort_;
}

}  // namespace formsim
