// A uniform grid over a path's segments, so that the closest point of the whole path is found
// by looking at the segments near the query instead of at all of them: the per-tick cost of the
// tracking metrics no longer grows with the path's length (a 500-lap path costs what one lap
// does). The answer is exactly Path::project's: the same segments win with the same ties, so
// no result moves (tests/unit/path/segment_grid_test.cpp compares the two on random queries).
#pragma once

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

  /// Cells and segment entries, for tests and benchmarks.
  std::size_t cellCount() const { return grid_.cells(); }
  std::size_t entryCount() const { return entries_.size(); }

 private:
  void build(double cell, const std::vector<std::uint32_t>& kept);
  const Path* path_;
  double minx_ = 0.0, miny_ = 0.0, maxx_ = 0.0, maxy_ = 0.0;  // the path's bounding box
  UniformGrid grid_;
  std::vector<std::uint32_t> first_;    // cell k's segments are entries_[first_[k], first_[k+1])
  std::vector<std::uint32_t> entries_;  // segment indices, ascending within a cell
};

}  // namespace formsim
