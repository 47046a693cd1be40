#include "spatial/point_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formsim {

void PointGrid::reserve(std::size_t points) {
  // build() makes at most 3N + 1 cells (see there).
  first_.reserve(3 * points + 2);
  entries_.reserve(points);
  cell_of_.reserve(points);
}

void PointGrid::build(std::span<const Vec2> points) {
  points_ = points;
  direct_ = points.size() <= kDirectUpTo;
  if (direct_) {  // one cell, in index order
    entries_.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) entries_[k] = static_cast<std::uint32_t>(k);
    return;
  }
  double minx = points[0].x(), maxx = minx, miny = points[0].y(), maxy = miny;
  for (const Vec2& q : points) {
    minx = std::min(minx, q.x());
    maxx = std::max(maxx, q.x());
    miny = std::min(miny, q.y());
    maxy = std::max(maxy, q.y());
  }
  const double w = maxx - minx, h = maxy - miny, n = static_cast<double>(points.size());
  // About one point per cell over the bounding box: (w / c + 1)(h / c + 1) <= 3N + 1 cells.
  grid_ = UniformGrid::over(minx, miny, maxx, maxy,
                            std::max({std::sqrt(w * h / n), std::max(w, h) / n, 1e-6}));
  first_.assign(grid_.cells() + 1, 0);
  cell_of_.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto c = static_cast<std::uint32_t>(
        grid_.index(grid_.cellX(points[k].x()), grid_.cellY(points[k].y())));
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

double PointGrid::nearestOther(std::size_t self, double bound) const {
  const Vec2& p = points_[self];
  // The least squared distance, and one square root: sqrt rounds monotonically, so this is the
  // least of the distances, bit for bit.
  double best2 = std::numeric_limits<double>::infinity();
  if (direct_) {
    for (std::size_t k = 0; k < points_.size(); ++k)
      if (k != self) best2 = std::min(best2, (p - points_[k]).squaredNorm());
    return std::min(bound, std::sqrt(best2));
  }
  // A bound of a few cells (a swarm's closest approach so far): the cells of the square around
  // it, row by row, are fewer than the rings around p's cell. Every point nearer than the bound
  // is in them (widened far above the rounding of the cell edges), and a farther one does not
  // change min(bound, ...): the same answer.
  if (std::isfinite(bound)) {
    const Cells c = cellsAround(p, bound * (1.0 + 1e-9) + 1e-9);
    if ((c.i1 - c.i0 + 1) * (c.j1 - c.j0 + 1) <= 9) {
      forEachRunIn(c, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t k = begin; k < end; ++k)
          if (entries_[k] != self)
            best2 = std::min(best2, (p - points_[entries_[k]]).squaredNorm());
      });
      return std::min(bound, std::sqrt(best2));
    }
  }
  const auto visit = [&](std::int64_t i, std::int64_t j) {
    const std::size_t c = grid_.index(i, j);
    for (std::uint32_t k = first_[c]; k < first_[c + 1]; ++k)
      if (entries_[k] != self) best2 = std::min(best2, (p - points_[entries_[k]]).squaredNorm());
  };
  grid_.ringSearch(p, visit, [&] { return std::min(bound, std::sqrt(best2)); });
  return std::min(bound, std::sqrt(best2));
}

}  // namespace formsim
