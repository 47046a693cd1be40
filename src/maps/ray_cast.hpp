// Exact ray casting on an occupancy grid, shared by the simulated laser and AMCL's beam model.
#pragma once

#include <mutex>
#include <vector>

#include "maps/occupancy_map.hpp"

namespace formsim {

/// Casts rays against the occupied cells (value 100) of a grid. The hit is found by an exact
/// Amanatides-Woo cell traversal; to skip open space it first jumps along the ray by the
/// clearance of the current cell: the distance from the cell's square to the nearest occupied
/// cell's square (the distance transform of the occupied cells dilated by one cell), which can
/// never skip an occupied cell since every point of the current cell is at least that far from
/// every occupied square. The result is the exact distance at which the ray enters the first
/// occupied cell. Unknown cells do not stop rays. Immutable after construction; safe to share
/// between threads.
class GridRayCaster {
 public:
  GridRayCaster() = default;
  explicit GridRayCaster(const OccupancyMap& map);

  /// Distance (m) from `origin` (world) along heading `angle` (rad, world frame) to the first
  /// occupied cell, or `max_range` if there is none within it. 0 if `origin` is inside an
  /// occupied cell.
  double cast(const Vec2& origin, double angle, double max_range) const;
  /// As cast(), with the direction given as a unit vector in the MAP frame and the origin in
  /// map-frame metres (see toMap); for callers that cast many rays from one pose.
  double castMap(double ox, double oy, double dx, double dy, double max_range) const;

  /// World point -> map frame (m).
  Vec2 toMap(const Vec2& world) const {
    const double x = world.x() - ox_, y = world.y() - oy_;
    return {cos_ * x + sin_ * y, -sin_ * x + cos_ * y};
  }
  double mapYaw() const { return yaw_; }
  bool empty() const { return width_ == 0; }

  /// A distance (m) within which every ray from the map-frame point (ox, oy) enters an
  /// occupied cell, whatever its direction: where the point's region of non-occupied cells
  /// (8-connected) does not reach the grid's edge, no ray can leave the grid without entering
  /// an occupied cell, and the first one it enters lies within the region's bounds grown by a
  /// cell. +infinity where a ray may leave the grid (and return max_range).
  double hitBound(double ox, double oy) const;
  /// Builds hitBound's table now (it is built at the first hitBound call otherwise): a run that
  /// will ask calls this while it is built, so its tick loop does not allocate.
  void prepareHitBounds() const;

 private:
  // One float per cell of the grid padded by a one-cell border (row stride width_ + 2):
  // >= 0 the safe jump in cells from anywhere in the cell, kOccupied, or kOutside for the
  // border. One load answers "blocked?", "left the grid?" and "how far may I jump?".
  std::vector<float> cells_;
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(stride_) +
           static_cast<std::size_t>(x + 1);
  }
  // hitBound per cell (width_ x height_, no border): its region's bound, or +infinity; built
  // by the first hitBound call.
  mutable std::once_flag hit_bound_once_;
  mutable std::vector<float> hit_bound_;
  int width_ = 0, height_ = 0, stride_ = 0;
  double res_ = 1.0, inv_res_ = 1.0;
  double ox_ = 0.0, oy_ = 0.0, yaw_ = 0.0, cos_ = 1.0, sin_ = 0.0;
};

}  // namespace formsim
