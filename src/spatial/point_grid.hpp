// A uniform grid over a set of points (the robots' positions of one instant), rebuilt every tick
// in O(N) without allocating once its capacity is reached: what replaces all-pairs work in the
// tick (the separation metric, the robots a laser can see). Queries give exactly what looking
// at every point gives: a point is skipped only when its cell is provably out of reach.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/pose.hpp"
#include "spatial/uniform_grid.hpp"

namespace formsim {

class PointGrid {
 public:
  /// Makes room for `points` points, so that build() never allocates for that many.
  void reserve(std::size_t points);
  /// Indexes `points` (kept by reference until the next build).
  void build(std::span<const Vec2> points);
  /// A temporary would be gone before the first query.
  void build(std::vector<Vec2>&&) = delete;

  /// The smallest |points[self] - points[j]| over j != self, computed as (a - b).norm(), if
  /// it is below `bound`; else `bound`. Cost: the cells within that distance.
  double nearestOther(std::size_t self, double bound) const;

  /// The points in the grid's order: by cell, cells row-major, ascending within a cell.
  /// Data laid out in this order is read in runs by forEachRunWithin.
  std::span<const std::uint32_t> order() const { return entries_; }

  /// Calls visit(begin, end) for runs [begin, end) of positions in order() that together hold
  /// every point within `radius` of p (and possibly a few farther ones, in cells the disc
  /// touches), in increasing position: a row of cells is one run.
  template <typename VisitRun>
  void forEachRunWithin(const Vec2& p, double radius, VisitRun&& visit) const {
    if (points_.empty()) return;
    if (direct_) {
      visit(std::uint32_t{0}, static_cast<std::uint32_t>(points_.size()));
      return;
    }
    forEachRunIn(cellsAround(p, radius), visit);
  }

  /// Calls visit(j) for every point j within `radius` of p (and possibly a few farther ones,
  /// in cells the disc touches), in the order of order().
  template <typename Visit>
  void forEachWithin(const Vec2& p, double radius, Visit&& visit) const {
    forEachRunWithin(p, radius, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) visit(entries_[k]);
    });
  }

 private:
  // The block of cells columns i0..i1, rows j0..j1.
  struct Cells {
    std::int64_t i0, i1, j0, j1;
  };
  // The cells the square of half side `radius` around p overlaps.
  Cells cellsAround(const Vec2& p, double radius) const {
    return {grid_.cellX(p.x() - radius), grid_.cellX(p.x() + radius), grid_.cellY(p.y() - radius),
            grid_.cellY(p.y() + radius)};
  }
  // visit(begin, end) for each row of the block that holds points: a run of order().
  template <typename VisitRun>
  void forEachRunIn(const Cells& c, VisitRun&& visit) const {
    for (std::int64_t j = c.j0; j <= c.j1; ++j) {
      const std::uint32_t begin = first_[grid_.index(c.i0, j)],
                          end = first_[grid_.index(c.i1, j) + 1];
      if (begin < end) visit(begin, end);
    }
  }
  // A few points are looked at one by one: a grid would cost more than it saves.
  static constexpr std::size_t kDirectUpTo = 12;
  std::span<const Vec2> points_;
  bool direct_ = false;
  UniformGrid grid_;
  std::vector<std::uint32_t> first_;    // cell c's points are entries_[first_[c], first_[c + 1])
  std::vector<std::uint32_t> entries_;  // point indices, ascending within a cell
  std::vector<std::uint32_t> cell_of_;  // scratch: each point's cell
};

}  // namespace formsim
