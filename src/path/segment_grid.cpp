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

double rectDistance(const Vec2& p, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
  return std::hypot(dx, dy);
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
  x0_ = minx;
  y0_ = miny;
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
    cell_ = cell;
    double maxx = x0_, maxy = y0_;
    for (const Vec2& q : path_->points()) {
      maxx = std::max(maxx, q.x());
      maxy = std::max(maxy, q.y());
    }
    nx_ = static_cast<std::int64_t>(std::floor((maxx - x0_) / cell_)) + 1;
    ny_ = static_cast<std::int64_t>(std::floor((maxy - y0_) / cell_)) + 1;
    // Count the entries first: too many (long segments over small cells) means coarser cells.
    std::size_t total = 0;
    for (std::uint32_t i : kept) {
      const Vec2 &a = (*path_)[i], &b = (*path_)[i + 1];
      const std::int64_t ci0 = cellX(std::min(a.x(), b.x())), ci1 = cellX(std::max(a.x(), b.x()));
      const std::int64_t cj0 = cellY(std::min(a.y(), b.y())), cj1 = cellY(std::max(a.y(), b.y()));
      total += static_cast<std::size_t>((ci1 - ci0 + 1) * (cj1 - cj0 + 1));
    }
    if (total > kMaxEntriesPerSegment * n + 64) {
      cell *= 2.0;
      continue;
    }
    first_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    const auto forCells = [&](std::uint32_t i, auto&& f) {
      const Vec2 &a = (*path_)[i], &b = (*path_)[i + 1];
      const std::int64_t ci0 = cellX(std::min(a.x(), b.x())), ci1 = cellX(std::max(a.x(), b.x()));
      const std::int64_t cj0 = cellY(std::min(a.y(), b.y())), cj1 = cellY(std::max(a.y(), b.y()));
      for (std::int64_t j = cj0; j <= cj1; ++j)
        for (std::int64_t k = ci0; k <= ci1; ++k) f(static_cast<std::size_t>(j * nx_ + k));
    };
    for (std::uint32_t i : kept) forCells(i, [&](std::size_t c) { ++first_[c + 1]; });
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    entries_.assign(total, 0);
    std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
    for (std::uint32_t i : kept) forCells(i, [&](std::size_t c) { entries_[fill[c]++] = i; });
    return;
  }
}

std::int64_t SegmentGrid::cellX(double x) const {
  const double f = std::floor((x - x0_) / cell_);
  return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
}

std::int64_t SegmentGrid::cellY(double y) const {
  const double f = std::floor((y - y0_) / cell_);
  return static_cast<std::int64_t>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
}

Path::Projection SegmentGrid::project(const Vec2& p) const {
  if (path_->size() < 2 || !std::isfinite(p.x()) || !std::isfinite(p.y())) return path_->project(p);
  Path::Projection best;
  best.distance = std::numeric_limits<double>::infinity();
  const auto visit = [&](std::int64_t i, std::int64_t j) {
    const std::size_t c = static_cast<std::size_t>(j * nx_ + i);
    for (std::uint32_t k = first_[c]; k < first_[c + 1]; ++k) path_->refine(p, entries_[k], best);
  };
  const std::int64_t cx = cellX(p.x()), cy = cellY(p.y());
  const double gx1 = x0_ + static_cast<double>(nx_) * cell_,
               gy1 = y0_ + static_cast<double>(ny_) * cell_;
  // Rings of cells around the query's cell, outwards, until every segment not yet seen lies
  // in cells farther away than the best found: those cells are the parts of the grid outside
  // the block searched so far, four slabs at most.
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
    double bound = std::numeric_limits<double>::infinity();
    if (bi0 > 0) bound = std::min(bound, rectDistance(p, x0_, y0_, bx0, gy1));
    if (bi1 < nx_ - 1) bound = std::min(bound, rectDistance(p, bx1, y0_, gx1, gy1));
    if (bj0 > 0) bound = std::min(bound, rectDistance(p, bx0, y0_, bx1, by0));
    if (bj1 < ny_ - 1) bound = std::min(bound, rectDistance(p, bx0, by1, bx1, gy1));
    // Cell edges are computed, segments were placed by division: allow for their rounding.
    if (bound - 1e-9 > best.distance) break;
  }
  return best;
}

}  // namespace formsim
