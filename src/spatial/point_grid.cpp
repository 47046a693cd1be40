#include "spatial/point_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formsim {

namespace {
double rectDistance(const Vec2& p, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
  return std::hypot(dx, dy);
}
}  // namespace

void PointGrid::reserve(std::size_t points) {
  // build() makes at most 3N + 1 cells (see there).
  first_.reserve(3 * points + 2);
  entries_.reserve(points);
  cell_of_.reserve(points);
}

void PointGrid::build(std::span<const Vec2> points) {
  points_ = points;
  if (points.empty()) return;
  double minx = points[0].x(), maxx = minx, miny = points[0].y(), maxy = miny;
  for (const Vec2& q : points) {
    minx = std::min(minx, q.x());
    maxx = std::max(maxx, q.x());
    miny = std::min(miny, q.y());
    maxy = std::max(maxy, q.y());
  }
  const double w = maxx - minx, h = maxy - miny, n = static_cast<double>(points.size());
  // About one point per cell over the bounding box: (w / c + 1)(h / c + 1) <= 3N + 1 cells.
  cell_ = std::max({std::sqrt(w * h / n), std::max(w, h) / n, 1e-6});
  x0_ = minx;
  y0_ = miny;
  nx_ = static_cast<std::int64_t>(std::floor(w / cell_)) + 1;
  ny_ = static_cast<std::int64_t>(std::floor(h / cell_)) + 1;
  first_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  cell_of_.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto c = static_cast<std::uint32_t>(cellY(points[k].y()) * nx_ + cellX(points[k].x()));
    cell_of_[k] = c;
    ++first_[c + 1];
  }
  for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
  entries_.resize(points.size());
  // first_[c] as the cursor of cell c (indices ascend within a cell), then moved back by one.
  for (std::size_t k = 0; k < points.size(); ++k)
    entries_[first_[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
  for (std::size_t c = first_.size() - 1; c > 0; --c) first_[c] = first_[c - 1];
  first_[0] = 0;
}

std::int64_t PointGrid::cellX(double x) const {
  const double f = std::floor((x - x0_) / cell_);
  return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
}

std::int64_t PointGrid::cellY(double y) const {
  const double f = std::floor((y - y0_) / cell_);
  return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
}

double PointGrid::nearestOther(std::size_t self, double bound) const {
  const Vec2& p = points_[self];
  double best = bound;
  const auto visit = [&](std::int64_t i, std::int64_t j) {
    const std::size_t c = static_cast<std::size_t>(j * nx_ + i);
    for (std::uint32_t k = first_[c]; k < first_[c + 1]; ++k)
      if (entries_[k] != self) best = std::min(best, (p - points_[entries_[k]]).norm());
  };
  const std::int64_t cx = cellX(p.x()), cy = cellY(p.y());
  const double gx1 = x0_ + static_cast<double>(nx_) * cell_,
               gy1 = y0_ + static_cast<double>(ny_) * cell_;
  // Rings of cells outwards until the cells not yet seen (four slabs of the grid at most) are
  // all farther than the best distance so far.
  for (std::int64_t r = 0;; ++r) {
    const std::int64_t i0 = cx - r, i1 = cx + r, j0 = cy - r, j1 = cy + r;
    const std::int64_t bi0 = std::max<std::int64_t>(i0, 0), bi1 = std::min(i1, nx_ - 1);
    const std::int64_t bj0 = std::max<std::int64_t>(j0, 0), bj1 = std::min(j1, ny_ - 1);
    for (std::int64_t j = bj0; j <= bj1; ++j) {
      if (j == j0 || j == j1) {
        for (std::int64_t i = bi0; i <= bi1; ++i) visit(i, j);
      } else {
        if (i0 >= 0) visit(i0, j);
        if (i1 < nx_ && i1 != i0) visit(i1, j);
      }
    }
    if (bi0 == 0 && bi1 == nx_ - 1 && bj0 == 0 && bj1 == ny_ - 1) break;
    const double bx0 = x0_ + static_cast<double>(bi0) * cell_,
                 bx1 = x0_ + static_cast<double>(bi1 + 1) * cell_;
    const double by0 = y0_ + static_cast<double>(bj0) * cell_,
                 by1 = y0_ + static_cast<double>(bj1 + 1) * cell_;
    double reach = std::numeric_limits<double>::infinity();
    if (bi0 > 0) reach = std::min(reach, rectDistance(p, x0_, y0_, bx0, gy1));
    if (bi1 < nx_ - 1) reach = std::min(reach, rectDistance(p, bx1, y0_, gx1, gy1));
    if (bj0 > 0) reach = std::min(reach, rectDistance(p, bx0, y0_, bx1, by0));
    if (bj1 < ny_ - 1) reach = std::min(reach, rectDistance(p, bx0, by1, bx1, gy1));
    // Cell edges are computed, points were placed by division: allow for their rounding.
    if (reach - 1e-9 > best) break;
  }
  return best;
}

}  // namespace formsim
