// Distance from every cell to the nearest occupied cell: the likelihood field of AMCL's laser
// model, and the safe step length of the accelerated ray caster.
#pragma once

#include <cmath>
#include <vector>

#include "maps/occupancy_map.hpp"

namespace formsim {

/// Exact squared Euclidean distance transform (Felzenszwalb & Huttenlocher 2012, two separable
/// passes of the lower envelope of parabolas, O(cells)). `occupied[i]` marks the feature cells;
/// the result is the squared distance in cells to the nearest one (a large value if none).
std::vector<double> squaredDistanceTransform(const std::vector<bool>& occupied, int width,
                                             int height);

/// Distance (m) from each cell centre to the nearest occupied cell centre, capped at
/// `max_dist` (nav2's laser_likelihood_max_dist, typical 2.0 m). Computed once per map.
class LikelihoodField {
 public:
  LikelihoodField() = default;
  LikelihoodField(const OccupancyMap& map, double max_dist);

  double maxDistance() const { return max_dist_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  /// Distance (m) at a cell; cells outside the grid are max distance.
  double cellDistance(int cx, int cy) const {
    if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return max_dist_;
    return dist_[static_cast<std::size_t>(cy) * width_ + cx];
  }
  /// Distance (m) at a world point: O(1), max distance outside the map.
  double distance(const Vec2& world) const {
    const Vec2 m = toMap(world);
    return cellDistance(static_cast<int>(std::floor(m.x() * inv_res_)),
                        static_cast<int>(std::floor(m.y() * inv_res_)));
  }
  /// World point -> map frame (m), with the origin's rotation cached.
  Vec2 toMap(const Vec2& world) const {
    const double dx = world.x() - ox_, dy = world.y() - oy_;
    return {cos_ * dx + sin_ * dy, -sin_ * dx + cos_ * dy};
  }
  const std::vector<float>& distances() const { return dist_; }

 private:
  std::vector<float> dist_;
  int width_ = 0, height_ = 0;
  double resolution_ = 1.0, inv_res_ = 1.0, max_dist_ = 0.0;
  double ox_ = 0.0, oy_ = 0.0, cos_ = 1.0, sin_ = 0.0;
};

}  // namespace formsim
