// Percentiles of per-tick samples, for the metrics that keep them (most metrics stream).
#pragma once

#include <vector>

namespace formsim {

/// Nearest-rank percentile: the ceil(q * n)-th smallest sample, q in (0, 1]; NaN for no
/// samples. Takes the samples by value because it partially reorders them.
double nearestRankPercentile(std::vector<double> samples, double q);

}  // namespace formsim
