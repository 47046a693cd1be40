// Localisation error of one robot: the pose its controller used each tick against the true
// pose that pose was formed from (both taken before the physics step).
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose.hpp"
#include "metrics/running_stats.hpp"
#include "metrics/tracking_metrics.hpp"

namespace formsim {

/// m, |estimate - truth| of the position: the one definition the metrics and the recorded
/// `localization_error` series share.
inline double positionError(const Pose2& estimate, const Pose2& truth) {
  return (estimate.position() - truth.position()).norm();
}
/// rad, estimate theta - truth theta wrapped to [-pi, pi) (`heading_error`).
inline double headingError(const Pose2& estimate, const Pose2& truth) {
  return wrapAngle(estimate.theta - truth.theta);
}

class LocalizationMetrics {
 public:
  /// m: the error counts from the first tick at or under it (the thesis's e_max), so a filter's
  /// initial convergence does not dominate the statistics.
  static constexpr double kConvergedWithin = 0.1;

  void add(const Pose2& estimate, const Pose2& truth);
  bool converged() const { return converged_; }
  /// localization_error_rms / _max / _p95 (m), heading_error_rms (rad); NaN if never converged.
  void write(MetricMap& out) const;
  /// Makes room for `ticks` samples, so that add() does not allocate during the run.
  void reserve(std::size_t ticks) { errors_.reserve(ticks); }

 private:
  bool converged_ = false;
  RunningStats error_, heading_error_;
  std::vector<double> errors_;  // position error per converged tick, for the p95
};

/// When a robot with AMCL is localized by its filter's own rule (PoseConfidence::localized,
/// AmclParams::localized_*): how long it took and how much of the run it held. Judged on the
/// belief the controller acted on each tick, so a run that never localizes says so in both.
class LocalizedTime {
 public:
  /// One tick: whether the rule held in its localize phase, and the tick's start time (s).
  void add(bool localized, double tick_start);
  /// time_to_localize (s from the start to the first tick localized; +infinity if never: a
  /// failure must not vanish from a mean as a NaN is dropped or read as "not measured") and
  /// localized_fraction (of the ticks, in [0, 1]).
  void write(MetricMap& out) const;

 private:
  double first_ = -1.0;  // s; < 0: not yet
  std::uint64_t ticks_ = 0, localized_ticks_ = 0;
};

}  // namespace formsim
