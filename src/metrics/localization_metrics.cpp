#include "metrics/localization_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/percentile.hpp"

namespace formsim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

template <class In>
void LocalizationMetrics::writePart(MetricMap& out, const std::string& suffix, In in) const {
  // Summed in tick order, as a RunningStats would: the same bits.
  double sum_sq = 0.0, heading_sq = 0.0, max = -kInf;
  std::vector<double> part;
  part.reserve(errors_.size());
  for (std::size_t i = 0; i < errors_.size(); ++i) {
    if (!in(i)) continue;
    const double e = errors_[i], h = headings_[i];
    sum_sq += e * e;
    heading_sq += h * h;
    max = std::max(max, e);
    part.push_back(e);
  }
  const bool any = !part.empty();
  const double n = static_cast<double>(part.size());
  out["localization_error_rms" + suffix] = any ? std::sqrt(sum_sq / n) : kInf;
  out["localization_error_max" + suffix] = any ? max : kInf;
  out["heading_error_rms" + suffix] = any ? std::sqrt(heading_sq / n) : kInf;
  out["localization_error_p95" + suffix] =
      any ? nearestRankPercentile(std::move(part), 0.95) : kInf;
}

void LocalizationMetrics::reserve(std::size_t ticks) {
  errors_.reserve(ticks);
  headings_.reserve(ticks);
  localized_.reserve(ticks);
}

void LocalizationMetrics::add(const Pose2& estimate, const Pose2& truth,
                              const Pose2& estimate_after, const Pose2& truth_after,
                              bool localized) {
  const double err = positionError(estimate, truth);
  errors_.push_back(err);
  headings_.push_back(headingError(estimate, truth));
  localized_.push_back(localized);
  last_estimate_ = estimate_after;
  last_truth_ = truth_after;
  if (!converged_ && err <= kConvergedWithin) {
    converged_ = true;
    converged_from_ = errors_.size() - 1;
  }
}

void LocalizationMetrics::write(MetricMap& out, bool judged) const {
  const std::size_t from = converged_ ? converged_from_ : errors_.size();
  writePart(out, "", [from](std::size_t i) { return i >= from; });
  writePart(out, "_whole", [](std::size_t) { return true; });
  if (judged) writePart(out, "_localized", [this](std::size_t i) { return localized_[i] != 0; });
  out["localization_error_final"] = positionError(last_estimate_, last_truth_);
  out["heading_error_final"] = std::abs(headingError(last_estimate_, last_truth_));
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
