// The frame of a uniform grid of square cells over a bounding box, and the one search both of
// formsim's grids make in it (spatial/point_grid.hpp over robots, path/segment_grid.hpp over a
// path's segments): rings of cells outwards from the query's cell until every cell not yet seen
// is farther than the best answer so far. Header-only; it owns no cells, only their geometry.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/pose.hpp"

namespace formsim {

struct UniformGrid {
  double x0 = 0.0, y0 = 0.0, cell = 1.0;  ///< the lower corner of cell (0, 0), the cell side
  std::int64_t nx = 1, ny = 1;            ///< cells along x and y

  /// Over [x0, x1] x [y0, y1] with cells of side `c` (> 0).
  static UniformGrid over(double x0, double y0, double x1, double y1, double c) {
    return {x0, y0, c, static_cast<std::int64_t>(std::floor((x1 - x0) / c)) + 1,
            static_cast<std::int64_t>(std::floor((y1 - y0) / c)) + 1};
  }
  std::size_t cells() const { return static_cast<std::size_t>(nx * ny); }
  std::size_t index(std::int64_t i, std::int64_t j) const {
    return static_cast<std::size_t>(j * nx + i);
  }
  /// The cell column of x (row of y), clamped to the grid.
  std::int64_t cellX(double x) const { return clampTo(std::floor((x - x0) / cell), nx); }
  std::int64_t cellY(double y) const { return clampTo(std::floor((y - y0) / cell), ny); }

  /// Calls visit(i, j) for the cells around p's, ring by ring, and stops when the cells left
  /// are all farther from p than best() (a distance that only shrinks as cells are visited).
  /// Every item closer to p than the final best() lies in a visited cell, provided each item
  /// is in every cell its bounding box overlaps (cell edges are computed, items were placed by
  /// division: the reach is allowed 1 nm of rounding).
  template <typename Visit, typename Best>
  void ringSearch(const Vec2& p, Visit&& visit, Best&& best) const {
    const std::int64_t cx = cellX(p.x()), cy = cellY(p.y());
    const double gx1 = x0 + static_cast<double>(nx) * cell,
                 gy1 = y0 + static_cast<double>(ny) * cell;
    for (std::int64_t r = 0;; ++r) {
      const std::int64_t i0 = cx - r, i1 = cx + r, j0 = cy - r, j1 = cy + r;
      const std::int64_t bi0 = std::max<std::int64_t>(i0, 0), bi1 = std::min(i1, nx - 1);
      const std::int64_t bj0 = std::max<std::int64_t>(j0, 0), bj1 = std::min(j1, ny - 1);
      for (std::int64_t j = bj0; j <= bj1; ++j) {
        if (j == j0 || j == j1) {
          for (std::int64_t i = bi0; i <= bi1; ++i) visit(i, j);
        } else {
          if (i0 >= 0) visit(i0, j);
          if (i1 < nx && i1 != i0) visit(i1, j);
        }
      }
      if (bi0 == 0 && bi1 == nx - 1 && bj0 == 0 && bj1 == ny - 1) return;
      // The cells not yet seen: the parts of the grid outside the block searched, four slabs.
      const double bx0 = x0 + static_cast<double>(bi0) * cell,
                   bx1 = x0 + static_cast<double>(bi1 + 1) * cell;
      const double by0 = y0 + static_cast<double>(bj0) * cell,
                   by1 = y0 + static_cast<double>(bj1 + 1) * cell;
      // Squared, one square root per ring: the 1e-9 below dwarfs how differently
      // sqrt(dx^2 + dy^2) and hypot round, so no cell is skipped that could hold the answer.
      double reach2 = std::numeric_limits<double>::infinity();
      if (bi0 > 0) reach2 = std::min(reach2, rectDistance2(p, x0, y0, bx0, gy1));
      if (bi1 < nx - 1) reach2 = std::min(reach2, rectDistance2(p, bx1, y0, gx1, gy1));
      if (bj0 > 0) reach2 = std::min(reach2, rectDistance2(p, bx0, y0, bx1, by0));
      if (bj1 < ny - 1) reach2 = std::min(reach2, rectDistance2(p, bx0, by1, bx1, gy1));
      if (std::sqrt(reach2) - 1e-9 > best()) return;
    }
  }

 private:
  static std::int64_t clampTo(double f, std::int64_t n) {
    return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(n - 1)));
  }
  static double rectDistance2(const Vec2& p, double ax, double ay, double bx, double by) {
    const double dx = std::max({ax - p.x(), 0.0, p.x() - bx});
    const double dy = std::max({ay - p.y(), 0.0, p.y() - by});
    return dx * dx + dy * dy;
  }
};

}  // namespace formsim
