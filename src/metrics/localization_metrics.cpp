#include "metrics/localization_metrics.hpp"

#include <limits>

#include "metrics/percentile.hpp"

namespace formsim {

void LocalizationMetrics::add(const Pose2& estimate, const Pose2& truth) {
  const double err = positionError(estimate, truth);
  if (!converged_ && err <= kConvergedWithin) converged_ = true;
  if (!converged_) return;
  error_.add(err);
  heading_error_.add(headingError(estimate, truth));
  errors_.push_back(err);
}

void LocalizationMetrics::write(MetricMap& out) const {
  out["localization_error_rms"] = error_.rms();
  out["localization_error_max"] = error_.max();
  out["heading_error_rms"] = heading_error_.rms();
  out["localization_error_p95"] = nearestRankPercentile(errors_, 0.95);
}

void LocalizedTime::add(bool localized, double tick_start) {
  ++ticks_;
  if (!localized) return;
  ++localized_ticks_;
  if (first_ < 0.0) first_ = tick_start;
}

void LocalizedTime::write(MetricMap& out) const {
  out["time_to_localize"] = first_ >= 0.0 ? first_ : std::numeric_limits<double>::infinity();
  out["localized_fraction"] =
      ticks_ ? static_cast<double>(localized_ticks_) / static_cast<double>(ticks_) : 0.0;
}

}  // namespace formsim
