#include "metrics/separation_metrics.hpp"

#include <algorithm>

namespace formsim {

void SeparationMetrics::add(std::size_t self, std::span<const Vec2> positions) {
  for (std::size_t j = 0; j < positions.size(); ++j)
    if (j != self)
      min_separation_ = std::min(min_separation_, (positions[self] - positions[j]).norm());
}

void SeparationMetrics::write(MetricMap& out) const {
  if (others_) out["min_separation"] = min_separation_;
}

}  // namespace formsim
