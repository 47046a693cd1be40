// Streaming statistics for metrics: no per-tick storage, so memory stays flat for long runs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace formsim {

class RunningStats {
 public:
  void add(double x) {
    ++n_;
    sum_ += x;
    sum_sq_ += x * x;
    sum_abs_ += std::abs(x);
    max_ = std::max(max_, x);
    min_ = std::min(min_, x);
  }
  std::uint64_t count() const { return n_; }
  double sum() const { return sum_; }
  /// NaN when empty: a metric over no samples is undefined, not zero.
  double mean() const { return n_ ? sum_ / static_cast<double>(n_) : nan(); }
  double absMean() const { return n_ ? sum_abs_ / static_cast<double>(n_) : nan(); }
  double rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : nan(); }
  double max() const { return n_ ? max_ : nan(); }
  double min() const { return n_ ? min_ : nan(); }

 private:
  static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
  std::uint64_t n_ = 0;
  double sum_ = 0.0, sum_sq_ = 0.0, sum_abs_ = 0.0;
  double max_ = -std::numeric_limits<double>::infinity();
  double min_ = std::numeric_limits<double>::infinity();
};

}  // namespace formsim
