// The closest any other robot came to this one (centre to centre, true poses).
#pragma once

#include <cstddef>
#include <limits>

#include "core/pose.hpp"
#include "metrics/tracking_metrics.hpp"
#include "spatial/point_grid.hpp"

namespace formsim {

class SeparationMetrics {
 public:
  /// `robots`: how many robots the run has; with one there is no separation to report.
  explicit SeparationMetrics(std::size_t robots) : others_(robots > 1) {}
  /// One tick: `grid` holds the true positions of every robot, `self` being this robot's
  /// index. Only the robots nearer than the closest so far are looked at.
  void add(std::size_t self, const PointGrid& grid) {
    min_separation_ = grid.nearestOther(self, min_separation_);
  }
  /// m; infinity before any other robot was seen.
  double minSeparation() const { return min_separation_; }
  /// min_separation (m), only in runs with more than one robot.
  void write(MetricMap& out) const;

 private:
  double min_separation_ = std::numeric_limits<double>::infinity();
  bool others_;
};

}  // namespace formsim
