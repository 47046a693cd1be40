// Formation metrics of one follower, judged from true poses (the controllers only ever see
// their localisation). Along-track followers are measured by (3.4) on the reference path (the
// leader's known path), offset followers by the Euclidean distance to the leader; both have an
// optimal position - d_target behind the leader on the track, or the leader plus the offset
// rotated into the leader's path direction - and (2.12)/(2.13) sum the distance to it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "core/formation_goal.hpp"
#include "metrics/running_stats.hpp"
#include "metrics/tracking_metrics.hpp"
#include "path/path.hpp"

namespace formsim {

/// Follows a robot's progress s along a path that may cross itself, by projecting only onto
/// the stretch near the previous progress. Before the first point s is negative.
class PathProgress {
 public:
  explicit PathProgress(const Path* path) : path_(path) {}
  double update(const Vec2& p);
  double s() const { return s_; }

 private:
  const Path* path_;
  double s_ = 0.0;
  bool started_ = false;
};

/// Metrics that are NaN by definition when the follower never formed (never entered the band):
/// not the sign of a broken computation that any other NaN metric is.
bool undefinedUntilFormed(std::string_view metric);

class FormationMetrics {
 public:
  /// `reference` may be null: offset followers then use the leader's true heading.
  /// `steady_after` < 0: the steady part starts when the follower first enters the band.
  FormationMetrics(const FormationGoal& goal, const Path* reference, double steady_after);

  /// One tick: true poses of the follower and its leader, and whether the leader had finished.
  void add(double time, const Pose2& self, const Pose2& leader, bool waiting, double dt,
           bool leader_finished = false);

  double distance() const { return distance_; }
  const Vec2& target() const { return target_; }
  /// m, the last tick's d - d_target: the value the distance_error_* metrics accumulate (3.5).
  double distanceError() const { return distance_error_; }
  /// m, the last tick's |self - target|: the value the formation_error_* metrics accumulate
  /// (2.13); the recorder keeps it as `target_distance`.
  double targetDistance() const { return target_distance_; }
  const FormationGoal& goal() const { return goal_; }
  double steadyErrorRms() const { return steady_.rms(); }
  /// m, the largest |d - d_target| over the steady part; NaN before it began.
  double steadyErrorPeak() const {
    return std::max(std::abs(steady_.max()), std::abs(steady_.min()));
  }
  void write(MetricMap& out) const;

 private:
  FormationGoal goal_;
  const Path* reference_;
  double steady_after_;
  PathProgress self_progress_, leader_progress_;
  double distance_ = 0.0;
  Vec2 target_ = Vec2::Zero();
  double distance_error_ = 0.0, target_distance_ = 0.0;  // the last tick's, m
  bool steady_started_ = false;
  RunningStats error_, steady_, formation_error_;
  double entered_band_at_ = -1.0;  // s, time of the first tick in the band
  double in_band_ticks_ = 0.0, ticks_ = 0.0, wait_time_ = 0.0, integral_ = 0.0;
  // The formation on the move: after the start transient and until the leader finished. A start
  // beside the leader (the thesis's P(0,0)) makes the whole-run closest approach 0 and adds a
  // wait before the formation forms, and a follower may stop for good beside a leader that has
  // finished; these show what happens in between (the wait at the 300 deg curve, the
  // near-approach without the safety check).
  double wait_time_steady_ = 0.0;
  double min_separation_steady_ = std::numeric_limits<double>::quiet_NaN();
};

/// String stability along a chain: how much a follower's steady distance error amplifies its
/// leader's (the ratio of their steady rms errors; > 1 grows down the chain).
double errorAmplification(const FormationMetrics& follower, const FormationMetrics& leader);

/// L-infinity string stability (Swaroop & Hedrick 1996): the ratio of the follower's steady peak
/// |distance error| to its leader's; a chain is string stable when it stays <= 1 down the chain.
double errorPeakAmplification(const FormationMetrics& follower, const FormationMetrics& leader);

}  // namespace formsim
