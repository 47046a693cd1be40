#include "localization/ray_cast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "localization/likelihood_field.hpp"

namespace formsim {

namespace {
// Clearances beyond this many cells do not speed up a cast noticeably; capping keeps floats
// small and is conservative.
constexpr double kMaxClearanceCells = 4096.0;
// Below this clearance (cells) the traversal walks cell by cell instead of jumping.
constexpr double kMinJumpCells = 2.5;
constexpr double kSqrt2 = 1.4142135623730951;
// Cells walked exactly before the clearance is consulted again.
constexpr int kWalkCells = 12;
}  // namespace

GridRayCaster::GridRayCaster(const OccupancyMap& map)
    : width_(map.width),
      height_(map.height),
      res_(map.resolution),
      inv_res_(1.0 / map.resolution),
      ox_(map.origin.x),
      oy_(map.origin.y),
      yaw_(map.origin.theta),
      cos_(std::cos(map.origin.theta)),
      sin_(std::sin(map.origin.theta)) {
  const std::size_t n = map.cells.size();
  blocked_.resize(n);
  std::vector<bool> occ(n);
  for (std::size_t i = 0; i < n; ++i) {
    occ[i] = map.cells[i] == OccupancyMap::kOccupied;
    blocked_[i] = occ[i] ? 1 : 0;
  }
  const std::vector<double> sq = squaredDistanceTransform(occ, width_, height_);
  clearance_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    clearance_[i] = static_cast<float>(std::min(std::sqrt(sq[i]), kMaxClearanceCells));
  }
}

double GridRayCaster::cast(const Vec2& origin, double angle, double max_range) const {
  const Vec2 o = toMap(origin);
  const double a = angle - yaw_;
  return castMap(o.x(), o.y(), std::cos(a), std::sin(a), max_range);
}

double GridRayCaster::castMap(double ox, double oy, double dx, double dy, double max_range) const {
  if (width_ == 0 || !(max_range > 0.0)) return max_range;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Work in cell units: p(t) = (px, py) + t (dx, dy), t in cells.
  const double px = ox * inv_res_, py = oy * inv_res_;
  const double tmax = max_range * inv_res_;
  const double W = width_, H = height_;

  // Clip the ray to the grid's box [0, W] x [0, H] (slab method).
  double t = 0.0, t_exit = tmax;
  for (int axis = 0; axis < 2; ++axis) {
    const double p = axis == 0 ? px : py, d = axis == 0 ? dx : dy, hi = axis == 0 ? W : H;
    if (d == 0.0) {
      if (p < 0.0 || p >= hi) return max_range;
      continue;
    }
    double t0 = (0.0 - p) / d, t1 = (hi - p) / d;
    if (t0 > t1) std::swap(t0, t1);
    t = std::max(t, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t > t_exit) return max_range;

  const int sx = dx > 0.0 ? 1 : -1, sy = dy > 0.0 ? 1 : -1;
  const double tdx = dx != 0.0 ? std::abs(1.0 / dx) : kInf;
  const double tdy = dy != 0.0 ? std::abs(1.0 / dy) : kInf;
  while (t < t_exit) {
    const double x = px + t * dx, y = py + t * dy;
    int cx = std::clamp(static_cast<int>(std::floor(x)), 0, width_ - 1);
    int cy = std::clamp(static_cast<int>(std::floor(y)), 0, height_ - 1);
    std::size_t idx = static_cast<std::size_t>(cy) * width_ + cx;
    if (blocked_[idx]) return t * res_;
    // Open space: jump by the guaranteed free distance.
    const double c = clearance_[idx];
    if (c > kMinJumpCells) {
      t += c - kSqrt2;
      continue;
    }
    // Near an obstacle: exact cell traversal from the current point. tx/ty are the ray
    // parameters at which the ray crosses the next vertical/horizontal cell boundary.
    double tx = dx != 0.0 ? t + (sx > 0 ? cx + 1 - x : x - cx) * tdx : kInf;
    double ty = dy != 0.0 ? t + (sy > 0 ? cy + 1 - y : y - cy) * tdy : kInf;
    for (int i = 0; i < kWalkCells; ++i) {
      if (tx < ty) {
        t = tx;
        tx += tdx;
        cx += sx;
      } else {
        t = ty;
        ty += tdy;
        cy += sy;
      }
      if (t >= t_exit || cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return max_range;
      idx = static_cast<std::size_t>(cy) * width_ + cx;
      if (blocked_[idx]) return t * res_;
    }
    // Resume from the cell the walk reached (t is on its boundary; its floor is that cell or
    // the previous one, both already known free).
  }
  return max_range;
}

}  // namespace formsim
