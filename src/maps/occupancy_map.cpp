#include "maps/occupancy_map.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace formsim {

std::vector<MapRectangle> mergeOccupiedRectangles(const OccupancyMap& map) {
  // A rectangle still growing upwards: cells [x0, x1) of rows [y0, current row).
  struct Open {
    int x0, x1, y0;
  };
  std::vector<MapRectangle> out;
  std::vector<Open> open, next;
  const auto close = [&](const Open& o, int y1) {
    const double r = map.resolution;
    const Vec2 local{0.5 * (o.x0 + o.x1) * r, 0.5 * (o.y0 + y1) * r};
    out.push_back(
        {map.mapToWorld(local), Vec2{(o.x1 - o.x0) * r, (y1 - o.y0) * r}, map.origin.theta});
  };
  for (int y = 0; y <= map.height; ++y) {
    next.clear();
    std::size_t k = 0;  // two-pointer walk over the (x-sorted) open rectangles
    int x = 0;
    while (y < map.height && x < map.width) {
      if (!map.occupied(x, y)) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < map.width && map.occupied(x, y)) ++x;
      // Open rectangles that end before this run cannot continue: close them.
      while (k < open.size() && open[k].x0 < x0) close(open[k++], y);
      if (k < open.size() && open[k].x0 == x0 && open[k].x1 == x) {
        next.push_back(open[k++]);  // same extent as the row below: grow it
      } else {
        next.push_back({x0, x, y});
      }
    }
    while (k < open.size()) close(open[k++], y);
    std::swap(open, next);
  }
  return out;
}

namespace {

std::pair<Vec2, Vec2> boundsOf(const std::vector<std::pair<Vec2, Vec2>>& segments) {
  Vec2 lo = segments.front().first, hi = lo;
  for (const auto& [a, b] : segments) {
    lo = lo.cwiseMin(a).cwiseMin(b);
    hi = hi.cwiseMax(a).cwiseMax(b);
  }
  return {lo, hi};
}

}  // namespace

double segmentGridCells(const std::vector<std::pair<Vec2, Vec2>>& segments, double resolution,
                        double margin) {
  if (segments.empty() || !(resolution > 0.0)) return 0.0;
  const auto [lo, hi] = boundsOf(segments);
  margin = std::max(margin, 0.0);
  const double w = std::ceil((hi.x() - lo.x() + 2.0 * margin) / resolution) + 1.0;
  const double h = std::ceil((hi.y() - lo.y() + 2.0 * margin) / resolution) + 1.0;
  return w * h;  // NaN for non-finite points: callers compare with !(cells <= cap)
}

OccupancyMap makeMapFromSegments(const std::vector<std::pair<Vec2, Vec2>>& segments,
                                 double resolution, double margin) {
  if (!(resolution > 0.0)) throw std::invalid_argument("makeMapFromSegments: resolution <= 0");
  if (segments.empty()) throw std::invalid_argument("makeMapFromSegments: no segments");
  if (!(segmentGridCells(segments, resolution, margin) <= kMaxGridCells))
    throw std::invalid_argument("makeMapFromSegments: more than kMaxGridCells cells");
  const auto [lo, hi] = boundsOf(segments);
  OccupancyMap map;
  map.resolution = resolution;
  margin = std::max(margin, 0.0);
  map.origin = Pose2{lo.x() - margin, lo.y() - margin, 0.0};
  map.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2.0 * margin) / resolution)) + 1;
  map.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2.0 * margin) / resolution)) + 1;
  map.cells.assign(static_cast<std::size_t>(map.width) * map.height, OccupancyMap::kFree);

  // Supercover traversal (Amanatides-Woo) of each segment: marks every cell the segment touches.
  for (const auto& [a, b] : segments) {
    const Vec2 p = map.worldToMap(a) / resolution, q = map.worldToMap(b) / resolution;
    int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
    const int ex = static_cast<int>(std::floor(q.x())), ey = static_cast<int>(std::floor(q.y()));
    const Vec2 d = q - p;
    const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double tdx = d.x() != 0.0 ? std::abs(1.0 / d.x()) : kInf;
    const double tdy = d.y() != 0.0 ? std::abs(1.0 / d.y()) : kInf;
    double tx = d.x() != 0.0 ? ((sx > 0 ? cx + 1 - p.x() : p.x() - cx) * tdx) : kInf;
    double ty = d.y() != 0.0 ? ((sy > 0 ? cy + 1 - p.y() : p.y() - cy) * tdy) : kInf;
    const int steps = std::abs(ex - cx) + std::abs(ey - cy);
    for (int i = 0;; ++i) {
      if (map.inside(cx, cy)) map.cells[map.index(cx, cy)] = OccupancyMap::kOccupied;
      if (i >= steps) break;
      // Through a cell corner exactly: mark both cells beside the corner (a supercover), since
      // rounding may put points of the segment in either.
      if (std::abs(tx - ty) < 1e-9) {
        if (map.inside(cx + sx, cy)) map.cells[map.index(cx + sx, cy)] = OccupancyMap::kOccupied;
        if (map.inside(cx, cy + sy)) map.cells[map.index(cx, cy + sy)] = OccupancyMap::kOccupied;
      }
      if (tx < ty) {
        cx += sx;
        tx += tdx;
      } else {
        cy += sy;
        ty += tdy;
      }
    }
  }
  return map;
}

}  // namespace formsim
