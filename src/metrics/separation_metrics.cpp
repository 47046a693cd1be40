#include "metrics/separation_metrics.hpp"

#include <algorithm>

namespace formsim {

void SeparationMetrics::write(MetricMap& out) const {
  if (others_) out["min_separation"] = min_separation_;
}

}  // namespace formsim
