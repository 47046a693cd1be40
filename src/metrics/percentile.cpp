#include "metrics/percentile.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace formsim {

double nearestRankPercentile(std::vector<double> samples, double q) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k =
      static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size()))) - 1;
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k),
                   samples.end());
  return samples[k];
}

}  // namespace formsim
