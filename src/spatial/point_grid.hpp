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

  /// Calls visit(j) for every point j within `radius` of p (and possibly a few farther ones,
  /// in cells the disc touches), in increasing j within a cell.
  template <typename Visit>
  void forEachWithin(const Vec2& p, double radius, Visit&& visit) const {
    if (points_.empty()) return;
    if (direct_) {
      for (std::size_t k = 0; k < points_.size(); ++k) visit(static_cast<std::uint32_t>(k));
      return;
    }
    const std::int64_t i0 = grid_.cellX(p.x() - radius), i1 = grid_.cellX(p.x() + radius);
    const std::int64_t j0 = grid_.cellY(p.y() - radius), j1 = grid_.cellY(p.y() + radius);
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        const std::size_t c = grid_.index(i, j);
        for (std::uint32_t k = first_[c]; k < first_[c + 1]; ++k) visit(entries_[k]);
      }
  }

 private:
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
