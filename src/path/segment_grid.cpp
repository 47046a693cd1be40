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

Path::Projection SegmentGrid::project(const Vec2& p, Cursor& cursor) const {
  const bool usable = path_->size() >= 2 && std::isfinite(p.x()) && std::isfinite(p.y());
  if (usable && cursor.clear >= 0.0) {
    Path::Projection best;
    best.distance = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = 0; k < cursor.count; ++k) path_->refine(p, cursor.near[k], best);
    // Every other segment was farther than `clear` from `at`, so farther than clear - moved
    // from p: it cannot tie with, let alone beat, an answer nearer than that. The margin
    // covers the rounding of the three distances, which is of the order of 1e-16 of them.
    const double moved = (p - cursor.at).norm();
    const double margin = 1e-9 * (1.0 + cursor.clear + moved);
    if (best.distance + moved + margin < cursor.clear) {
      cursor.segment = best.segment;
      return best;
    }
  }
  const Path::Projection best = project(p, cursor.segment);
  cursor.segment = best.segment;
  cursor.clear = -1.0;
  // The segments within a cell of the answer: the cursor then holds while the point moves
  // about half a cell.
  if (!usable) return best;
  if (cursor.backoff > 0) {
    --cursor.backoff;
    return best;
  }
  constexpr std::uint32_t kBackoff = 32;
  bool filled = false;
  for (const double reach : {1.0, 0.25, 0.0625})
    if ((filled = gather(p, best.distance + reach * grid_.cell, cursor))) break;
  if (!filled) cursor.backoff = kBackoff;
  return best;
}

bool SegmentGrid::gather(const Vec2& p, double clear, Cursor& cursor) const {
  cursor.count = 0;
  bool fits = true;
  const auto visit = [&](std::int64_t i, std::int64_t j) {
    const std::size_t c = grid_.index(i, j);
    for (std::uint32_t k = first_[c]; k < first_[c + 1] && fits; ++k) {
      const std::uint32_t s = entries_[k];
      // As refine computes it.
      if (!(pointSegmentDistance(p, (*path_)[s], (*path_)[s + 1]) <= clear)) continue;
      bool listed = false;  // a segment is in every cell its box overlaps
      for (std::uint32_t m = 0; m < cursor.count; ++m) listed = listed || cursor.near[m] == s;
      if (listed) continue;
      if (cursor.count == Cursor::kNear) {
        fits = false;
        return;
      }
      cursor.near[cursor.count++] = s;
    }
  };
  // Every segment nearer than `clear` is in a cell this visits (ringSearch's invariant).
  grid_.ringSearch(p, visit, [&] { return fits ? clear : -1.0; });
  if (!fits) return false;
  cursor.at = p;
  cursor.clear = clear;
  return true;
}

}  // namespace formsim
