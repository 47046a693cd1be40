#include "metrics/tracking_metrics.hpp"

#include "metrics/percentile.hpp"

namespace formsim {

TrackingMetrics::TrackingMetrics(const Path* path) : path_(path) {
  if (path_ != nullptr && !path_->empty()) grid_.emplace(*path_);
}

void TrackingMetrics::add(const Pose2& seen, const Pose2& truth, const Pose2& odom) {
  // Cross-track error: distance to the nearest point of the whole path (on the Eight's crossing
  // either branch is "on the path").
  if (path_ != nullptr && !path_->empty()) {
    const Path::Projection a = grid_->project(seen.position());
    const Path::Projection b = grid_->project(truth.position());
    tracking_.add(a.distance);
    path_error_.add(b.distance);
    path_errors_.push_back(b.distance);
  }
  last_truth_ = truth;
  last_odom_ = odom;
  has_sample_ = true;
}

void TrackingMetrics::addContacts(int begun, bool touching, double dt) {
  collisions_ += begun;
  if (touching) contact_time_ += dt;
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
}

}  // namespace formsim
