// A uniform grid over a path's segments, so that the closest point of the whole path is found
// by looking at the segments near the query instead of at all of them: the per-tick cost of the
// tracking metrics no longer grows with the path's length (a 500-lap path costs what one lap
// does). The answer is exactly Path::project's: the same segments win with the same ties, so
// no result moves (tests/unit/path/segment_grid_test.cpp compares the two on random queries).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "path/path.hpp"
#include "spatial/uniform_grid.hpp"

namespace formsim {

class SegmentGrid {
 public:
  /// Indexes `path`, which must outlive the grid and not change while it is used.
  explicit SegmentGrid(const Path& path);

  /// Path::project(p): the closest point over the whole path, ties to the lower segment.
  Path::Projection project(const Vec2& p) const;
  /// The same answer, the search started from segment `hint` (the previous projection's, for
  /// a robot that moved a little): its distance bounds the search from the first cell on, so
  /// the other segments there are mostly rejected by their boxes.
  Path::Projection project(const Vec2& p, std::size_t hint) const;

  /// What a search leaves for the next ones near it: the segments within `clear` of where it
  /// was made, every other indexed segment being farther.
  struct Cursor {
    static constexpr std::size_t kNear = 16;
    Vec2 at = Vec2::Zero();
    double clear = -1.0;        ///< < 0: nothing known, search
    std::size_t segment = 0;    ///< the last answer's, the next search's start
    std::uint32_t backoff = 0;  ///< full searches before the next try to fill `near`
    std::uint32_t count = 0;    ///< near[0, count)
    std::array<std::uint32_t, kNear> near{};
  };
  /// The same answer again, for a point that moves a little from query to query (a robot's
  /// tick by tick): the segments near the cursor's last search are tried, and the answer
  /// stands if every other one is provably farther (the triangle inequality, with a margin
  /// far above the rounding). Else a full search, which also refreshes the cursor: the
  /// segments within one cell beyond its answer, or within a narrower margin where there are
  /// more than it holds (far from a circle, say, where every segment is about as near); where
  /// even those do not fit, it tries again only after a few more searches.
  Path::Projection project(const Vec2& p, Cursor& cursor) const;

  /// Cells and segment entries, for tests and benchmarks.
  std::size_t cellCount() const { return grid_.cells(); }
  std::size_t entryCount() const { return entries_.size(); }

 private:
  void build(double cell, const std::vector<std::uint32_t>& kept);
  // Lists in `cursor` the indexed segments within `clear` of p (false: more than it holds).
  bool gather(const Vec2& p, double clear, Cursor& cursor) const;
  const Path* path_;
  double minx_ = 0.0, miny_ = 0.0, maxx_ = 0.0, maxy_ = 0.0;  // the path's bounding box
  UniformGrid grid_;
  std::vector<std::uint32_t> first_;    // cell k's segments are entries_[first_[k], first_[k+1])
  std::vector<std::uint32_t> entries_;  // segment indices, ascending within a cell
};

}  // namespace formsim
