#include "metrics/localization_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/percentile.hpp"

namespace formsim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

void LocalizationMetrics::Part::add(double err, double heading_err) {
  error.add(err);
  heading.add(heading_err);
  errors.push_back(err);
}

void LocalizationMetrics::Part::write(MetricMap& out, const std::string& suffix) const {
  const bool any = !errors.empty();
  out["localization_error_rms" + suffix] = any ? error.rms() : kInf;
  out["localization_error_max" + suffix] = any ? error.max() : kInf;
  out["heading_error_rms" + suffix] = any ? heading.rms() : kInf;
  out["localization_error_p95" + suffix] = any ? nearestRankPercentile(errors, 0.95) : kInf;
}

void LocalizationMetrics::reserve(std::size_t ticks) {
  for (Part* p : {&converged_part_, &whole_, &localized_}) p->errors.reserve(ticks);
}

void LocalizationMetrics::add(const Pose2& estimate, const Pose2& truth,
                              const Pose2& estimate_after, const Pose2& truth_after,
                              bool localized) {
  const double err = positionError(estimate, truth);
  const double heading = headingError(estimate, truth);
  whole_.add(err, heading);
  if (localized) localized_.add(err, heading);
  final_error_ = positionError(estimate_after, truth_after);
  final_heading_ = std::abs(headingError(estimate_after, truth_after));
  if (!converged_ && err <= kConvergedWithin) converged_ = true;
  if (converged_) converged_part_.add(err, heading);
}

void LocalizationMetrics::write(MetricMap& out, bool judged) const {
  converged_part_.write(out, "");
  whole_.write(out, "_whole");
  if (judged) localized_.write(out, "_localized");
  out["localization_error_final"] = final_error_;
  out["heading_error_final"] = final_heading_;
}

void GateMetrics::add(int state, double tick_start, int contacts_begun) {
  constexpr int kActing = 0, kRelocalizing = 3;
  if (state == kActing && first_act_ < 0.0) first_act_ = tick_start;
  if (state == kRelocalizing && previous_ != kRelocalizing) {
    ++kidnaps_;
    kidnapped_at_ = tick_start;
  }
  if (state == kActing && previous_ == kRelocalizing)
    worst_relocalize_ = std::max(worst_relocalize_, tick_start - kidnapped_at_);
  // Waiting for the formation (2) the robot is localized and stands.
  if (state == 1 || state == kRelocalizing) contacts_ += static_cast<std::uint64_t>(contacts_begun);
  previous_ = state;
}

void GateMetrics::write(MetricMap& out) const {
  out["time_to_act"] = first_act_ >= 0.0 ? first_act_ : kInf;
  out["kidnaps_detected"] = static_cast<double>(kidnaps_);
  out["time_to_relocalize"] = previous_ == 3 ? kInf : worst_relocalize_;
  out["contacts_unlocalized"] = static_cast<double>(contacts_);
}

void LocalizedTime::add(bool localized, double tick_start) {
  ++ticks_;
  if (!localized) return;
  ++localized_ticks_;
  if (first_ < 0.0) first_ = tick_start;
}

void LocalizedTime::write(MetricMap& out) const {
  out["time_to_localize"] = first_ >= 0.0 ? first_ : kInf;
  out["localized_fraction"] =
      ticks_ ? static_cast<double>(localized_ticks_) / static_cast<double>(ticks_) : 0.0;
}

}  // namespace formsim
