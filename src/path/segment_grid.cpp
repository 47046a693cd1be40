#include "path/segment_grid.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace formsim {

namespace {

// Segments with bit-identical end points (the laps of a generated path repeat the first one's
// points exactly): the later one is at exactly the same distance from every point and loses
// every tie, so it can never be the answer and need not be indexed.
struct SegmentKey {
  std::array<std::uint64_t, 4> bits;
  bool operator==(const SegmentKey&) const = default;
};
struct SegmentKeyHash {
  std::size_t operator()(const SegmentKey& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (std::uint64_t b : k.bits) h = (h ^ b) * 0x100000001b3ULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
SegmentKey keyOf(const Vec2& a, const Vec2& b) {
  return {{std::bit_cast<std::uint64_t>(a.x()), std::bit_cast<std::uint64_t>(a.y()),
           std::bit_cast<std::uint64_t>(b.x()), std::bit_cast<std::uint64_t>(b.y())}};
}

// Cells per indexed segment aimed at, and the most entries a segment may make on average
// before the cells are made coarser (long segments cover many small cells).
constexpr double kCellsPerSegment = 1.0;
constexpr std::size_t kMaxEntriesPerSegment = 8;

}  // namespace

SegmentGrid::SegmentGrid(const Path& path) : path_(&path) {
  if (path.size() < 2) return;
  double minx = path[0].x(), maxx = minx, miny = path[0].y(), maxy = miny;
  for (const Vec2& q : path.points()) {
    minx = std::min(minx, q.x());
    maxx = std::max(maxx, q.x());
    miny = std::min(miny, q.y());
    maxy = std::max(maxy, q.y());
  }
  minx_ = minx;
  miny_ = miny;
  maxx_ = maxx;
  maxy_ = maxy;
  std::unordered_set<SegmentKey, SegmentKeyHash> seen;
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (seen.insert(keyOf(path[i], path[i + 1])).second)
      kept.push_back(static_cast<std::uint32_t>(i));
  const double w = maxx - minx, h = maxy - miny;
  const double segments = static_cast<double>(kept.size());
  // About one cell per segment over the bounding box; a path along a line gets a row of cells.
  double cell = std::sqrt(w * h / (segments * kCellsPerSegment));
  cell = std::max({cell, std::max(w, h) / (segments * kCellsPerSegment), 1e-6});
  build(cell, kept);
}

void SegmentGrid::build(double cell, const std::vector<std::uint32_t>& kept) {
  const std::size_t n = kept.size();
  for (;;) {
    grid_ = UniformGrid::over(minx_, miny_, maxx_, maxy_, cell);
    // The cells each segment's bounding box overlaps: columns i0..i1, rows j0..j1.
    struct Range {
      std::int64_t i0, i1, j0, j1;
    };
    const auto rangeOf = [&](std::uint32_t i) {
      const Vec2 &a = (*path_)[i], &b = (*path_)[i + 1];
      return Range{grid_.cellX(std::min(a.x(), b.x())), grid_.cellX(std::max(a.x(), b.x())),
                   grid_.cellY(std::min(a.y(), b.y())), grid_.cellY(std::max(a.y(), b.y()))};
    };
    const auto forCells = [&](std::uint32_t i, auto&& f) {
      const Range r = rangeOf(i);
      for (std::int64_t j = r.j0; j <= r.j1; ++j)
        for (std::int64_t k = r.i0; k <= r.i1; ++k) f(grid_.index(k, j));
    };
    // Too many entries (long segments over small cells) means coarser cells.
    std::size_t total = 0;
    for (std::uint32_t i : kept) {
      const Range r = rangeOf(i);
      total += static_cast<std::size_t>((r.i1 - r.i0 + 1) * (r.j1 - r.j0 + 1));
    }
    if (total > kMaxEntriesPerSegment * n + 64) {
      cell *= 2.0;
      continue;
    }
    first_.assign(grid_.cells() + 1, 0);
    for (std::uint32_t i : kept) forCells(i, [&](std::size_t c) { ++first_[c + 1]; });
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    entries_.assign(total, 0);
    std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
    for (std::uint32_t i : kept) forCells(i, [&](std::size_t c) { entries_[fill[c]++] = i; });
    return;
  }
}

Path::Projection SegmentGrid::project(const Vec2& p) const {
  return project(p, std::numeric_limits<std::size_t>::max());
}

Path::Projection SegmentGrid::project(const Vec2& p, std::size_t hint) const {
  if (path_->size() < 2 || !std::isfinite(p.x()) || !std::isfinite(p.y())) return path_->project(p);
  Path::Projection best;
  best.distance = std::numeric_limits<double>::infinity();
  // Order does not change the answer (Path::refine breaks ties by index), only the work.
  if (hint < path_->size() - 1) path_->refine(p, hint, best);
  const auto visit = [&](std::int64_t i, std::int64_t j) {
    const std::size_t c = grid_.index(i, j);
    for (std::uint32_t k = first_[c]; k < first_[c + 1]; ++k) path_->refine(p, entries_[k], best);
  };
  grid_.ringSearch(p, visit, [&] { return best.distance; });
  return best;
}

}  // namespace formsim
