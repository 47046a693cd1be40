// Localisation error of one robot: the pose its controller used each tick against the true
// pose that pose was formed from (both taken before the physics step).
#pragma once

#include <cstdint>
#include <string>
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

  /// One tick: the estimate the controller used and the truth it was formed from; the estimate
  /// carried to the end of the tick and the truth then (the final errors compare those); and
  /// whether the localizer's own rule held (for the localized part).
  void add(const Pose2& estimate, const Pose2& truth, const Pose2& estimate_after,
           const Pose2& truth_after, bool localized);
  bool converged() const { return converged_; }
  /// Over three parts of the run, each with a value even when the part is empty (+infinity,
  /// as a failure, never NaN, which a mean drops or reads as "not measured"):
  /// localization_error_rms / _max / _p95 (m) and heading_error_rms (rad) from convergence;
  /// the same with `_whole` over every tick; with `judged`, the same with `_localized` over
  /// the ticks the localizer's rule held. Also localization_error_final (m) and
  /// heading_error_final (rad, absolute) at the end.
  void write(MetricMap& out, bool judged) const;
  /// Makes room for `ticks` samples, so that add() does not allocate during the run.
  void reserve(std::size_t ticks);

 private:
  // The part of the ticks `in` selects, as metrics named with `suffix`.
  template <class In>
  void writePart(MetricMap& out, const std::string& suffix, In in) const;
  // Per tick, so that each part is a pass at the end rather than three accumulators a tick.
  std::vector<double> errors_, headings_;
  std::vector<std::uint8_t> localized_;
  bool converged_ = false;
  std::size_t converged_from_ = 0;    // the first converged tick
  Pose2 last_estimate_, last_truth_;  // after the last tick's step, for the final errors
};

/// A gated robot (localization.until_localized): when it first acted, the kidnappings its gate
/// detected and how long it took to trust its estimate again, and the contacts it had while
/// the gate held it (which the gate's behaviours must avoid).
class GateMetrics {
 public:
  /// One tick: the gate's state (GateState, 0 acting), the tick's start time (s) and the
  /// contacts that began in it.
  void add(int state, double tick_start, int contacts_begun);
  /// time_to_act (s; +infinity if never), kidnaps_detected, time_to_relocalize (s, the longest
  /// from a detected kidnapping to acting again; +infinity if the last one never ended; 0
  /// without one), contacts_unlocalized (contacts begun while not localized).
  void write(MetricMap& out) const;

 private:
  double first_act_ = -1.0, kidnapped_at_ = -1.0, worst_relocalize_ = 0.0;
  int previous_ = -1;
  std::uint64_t kidnaps_ = 0, contacts_ = 0;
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
