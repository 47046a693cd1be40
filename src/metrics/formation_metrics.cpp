#include "metrics/formation_metrics.hpp"

#include <cmath>
#include <limits>

namespace formsim {

namespace {
// The point at arc length s, extended straight beyond both ends.
Vec2 pointAtExtended(const Path& path, double s) {
  if (s < 0.0 && path.size() >= 2) {
    const Vec2 dir = (path[1] - path[0]).normalized();
    return path[0] + s * dir;
  }
  return path.pointAt(s);
}

double headingAt(const Path& path, double s) {
  return path.size() < 2 ? 0.0 : path.segmentHeading(path.segmentAt(s));
}
}  // namespace

double PathProgress::update(const Vec2& p) {
  if (path_ == nullptr || path_->size() < 2) return 0.0;
  // Robots move millimetres per tick; the window keeps the Eight's crossing unambiguous.
  const double lo = started_ ? s_ - 0.3 : 0.0, hi = started_ ? s_ + 0.6 : 0.6;
  const Path::Projection proj = path_->projectWithin(p, lo, hi);
  s_ = proj.s;
  if (proj.s <= 0.0) {
    // Behind the first point: negative progress along the first segment's direction.
    const Vec2 dir = ((*path_)[1] - (*path_)[0]).normalized();
    s_ = std::min(0.0, (p - (*path_)[0]).dot(dir));
  }
  started_ = true;
  return s_;
}

FormationMetrics::FormationMetrics(const FormationGoal& goal, const Path* reference,
                                   double steady_after)
    : goal_(goal),
      reference_(reference),
      steady_after_(steady_after),
      self_progress_(reference),
      leader_progress_(reference) {}

void FormationMetrics::add(double time, const Pose2& self, const Pose2& leader, bool waiting,
                           double dt, bool leader_finished) {
  const bool along = goal_.kind == FormationGoal::Kind::kAlongTrack && reference_ != nullptr;
  if (along) {
    const double s_leader = leader_progress_.update(leader.position());
    const double s_self = self_progress_.update(self.position());
    distance_ = s_leader - s_self;  // (3.4) from true poses
    target_ = pointAtExtended(*reference_, s_leader - goal_.d_target);
  } else {
    distance_ = (leader.position() - self.position()).norm();
    double heading = leader.theta;
    if (reference_ != nullptr)
      heading = headingAt(*reference_, leader_progress_.update(leader.position()));
    target_ = leader.position() + rotate(goal_.offset, heading);
  }
  const double e = distance_error_ = distance_ - goal_.d_target;
  const bool in_band = std::abs(e) <= goal_.band;
  if (in_band && entered_band_at_ < 0.0) entered_band_at_ = time;
  if (!steady_started_) steady_started_ = steady_after_ < 0.0 ? in_band : time >= steady_after_;
  error_.add(e);
  if (steady_started_) steady_.add(e);
  const double fe = target_distance_ = (self.position() - target_).norm();  // (2.13)
  formation_error_.add(fe);
  integral_ += fe * dt;
  ticks_ += 1.0;
  in_band_ticks_ += in_band ? 1.0 : 0.0;
  if (waiting) wait_time_ += dt;
  if (steady_started_ && !leader_finished) {
    if (waiting) wait_time_steady_ += dt;
    const double apart = (leader.position() - self.position()).norm();
    if (!(apart >= min_separation_steady_)) min_separation_steady_ = apart;  // NaN: first tick
  }
}

void FormationMetrics::write(MetricMap& out) const {
  out["distance_error_mean"] = error_.mean();  // (3.5)
  out["distance_error_abs_mean"] = error_.absMean();
  out["distance_error_rms"] = error_.rms();
  out["distance_error_mean_steady"] = steady_.mean();
  out["distance_error_abs_mean_steady"] = steady_.absMean();
  out["distance_error_rms_steady"] = steady_.rms();
  out["formation_error_sum"] = formation_error_.sum();  // (2.12)
  out["formation_error_mean"] = formation_error_.mean();
  out["formation_error_rms"] = formation_error_.rms();
  out["formation_error_max"] = formation_error_.max();
  out["formation_error_integral"] = integral_;
  out["time_in_formation"] = ticks_ > 0.0 ? in_band_ticks_ / ticks_ : 0.0;
  out["wait_time"] = wait_time_;
  out["wait_time_steady"] = wait_time_steady_;
  out["min_separation_steady"] = min_separation_steady_;  // to the leader; NaN: never
  // How fast the formation is first reached (the thesis: smaller headMargin converges faster).
  out["time_to_formation"] =
      entered_band_at_ >= 0.0 ? entered_band_at_ : std::numeric_limits<double>::quiet_NaN();
}

bool undefinedUntilFormed(std::string_view metric) {
  // Every steady metric (and the chain ratio of two) covers the part after the formation formed.
  return metric == "time_to_formation" || metric == "error_amplification" ||
         metric == "error_peak_amplification" || metric.ends_with("_steady");
}

double errorAmplification(const FormationMetrics& follower, const FormationMetrics& leader) {
  return follower.steadyErrorRms() / leader.steadyErrorRms();
}

double errorPeakAmplification(const FormationMetrics& follower, const FormationMetrics& leader) {
  return follower.steadyErrorPeak() / leader.steadyErrorPeak();
}

}  // namespace formsim
