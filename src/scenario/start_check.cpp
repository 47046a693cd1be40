#include "scenario/start_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/params.hpp"

namespace formsim {

namespace {

// Messages built with a stream: GCC 12's -Wrestrict misfires on chained std::string operator+.
template <typename... T>
std::string cat(const T&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

std::string at(const Vec2& p) {
  return cat("(", formatNumber(p.x()), ", ", formatNumber(p.y()), ")");
}

std::string mapProblem(const OccupancyMap& map, const std::string& file, const Vec2& p,
                       double radius) {
  const auto [cx, cy] = map.worldToCell(p);
  if (!map.inside(cx, cy))
    return cat("the robot starts at ", at(p), " m, outside the map ", file, " (", map.width, " x ",
               map.height, " cells from ", at(map.origin.position()), " m)");
  const int reach = static_cast<int>(std::ceil(radius / map.resolution)) + 1;
  for (int y = std::max(0, cy - reach); y <= std::min(map.height - 1, cy + reach); ++y)
    for (int x = std::max(0, cx - reach); x <= std::min(map.width - 1, cx + reach); ++x)
      if (map.occupied(x, y) && (map.cellCenter(x, y) - p).norm() < radius)
        return cat("the robot starts at ", at(p), " m on occupied cells of the map ", file,
                   " (cell ", x, ", ", y, ")");
  return "";
}

// The corners of a robot's body at its start pose.
std::array<Vec2, 4> corners(const RobotSpec& r) {
  const Vec2 half(0.5 * r.body.length, 0.5 * r.body.width);
  const Vec2 c = r.start.position();
  return {c + rotate(Vec2(half.x(), half.y()), r.start.theta),
          c + rotate(Vec2(-half.x(), half.y()), r.start.theta),
          c + rotate(Vec2(-half.x(), -half.y()), r.start.theta),
          c + rotate(Vec2(half.x(), -half.y()), r.start.theta)};
}

// Separating axes: two convex boxes are apart iff their projections on one of the four edge
// normals are. A gap or a contact of under 1 nm counts as apart (robots placed side by side).
bool bodiesOverlap(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) {
  constexpr double kTouch = 1e-9;
  for (const auto* box : {&a, &b}) {
    for (int e = 0; e < 2; ++e) {
      const Vec2 edge = (*box)[e + 1] - (*box)[e];
      const Vec2 axis = Vec2(-edge.y(), edge.x()).normalized();
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const Vec2& p : a)
        amin = std::min(amin, p.dot(axis)), amax = std::max(amax, p.dot(axis));
      for (const Vec2& p : b)
        bmin = std::min(bmin, p.dot(axis)), bmax = std::max(bmax, p.dot(axis));
      if (amax <= bmin + kTouch || bmax <= amin + kTouch) return false;
    }
  }
  return true;
}

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> overlappingStarts(
    const std::vector<RobotSpec>& robots) {
  // Cells as wide as the largest body's diagonal: overlapping bodies are in the same or in
  // neighbouring cells. Coordinates are bounded (kWorldCoordinate), so cell indices fit.
  double cell = 0.0;
  for (const RobotSpec& r : robots) cell = std::max(cell, std::hypot(r.body.length, r.body.width));
  if (robots.size() < 2 || !(cell > 0.0)) return std::nullopt;
  const auto key = [cell](const Vec2& p) {
    return std::pair<std::int64_t, std::int64_t>{
        static_cast<std::int64_t>(std::floor(p.x() / cell)),
        static_cast<std::int64_t>(std::floor(p.y() / cell))};
  };
  std::vector<std::size_t> order(robots.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(key(robots[a].start.position()), a) <
           std::pair(key(robots[b].start.position()), b);
  });
  std::vector<std::array<Vec2, 4>> box(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) box[i] = corners(robots[i]);
  std::optional<std::pair<std::size_t, std::size_t>> found;
  const auto consider = [&](std::size_t i, std::size_t j) {
    const std::pair<std::size_t, std::size_t> pair{std::min(i, j), std::max(i, j)};
    if (i != j && (!found || pair < *found) && bodiesOverlap(box[i], box[j])) found = pair;
  };
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto [kx, ky] = key(robots[i].start.position());
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::pair<std::int64_t, std::int64_t> k{kx + dx, ky + dy};
        auto it = std::lower_bound(
            order.begin(), order.end(), k,
            [&](std::size_t a, const auto& v) { return key(robots[a].start.position()) < v; });
        for (; it != order.end() && key(robots[*it].start.position()) == k; ++it) consider(i, *it);
      }
    }
  }
  return found;
}

std::string startProblem(const WorldSpec& world, const RobotSpec& robot) {
  const Vec2 p = robot.start.position();
  const double radius = 0.5 * std::min(robot.body.length, robot.body.width);
  for (std::size_t i = 0; i < world.boxes.size(); ++i) {
    const WorldSpec::Box& b = world.boxes[i];
    // The distance from p to the box: zero inside it.
    const Vec2 local = rotate(p - b.center, -b.angle);
    const Vec2 out = (local.cwiseAbs() - 0.5 * b.size).cwiseMax(0.0);
    if (out.norm() < radius)
      return cat("the robot starts at ", at(p), " m inside or against world.boxes[", i,
                 "] (the robot's body reaches ", formatNumber(radius), " m)");
  }
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    const WorldSpec::Wall& w = world.walls[i];
    const std::size_t n = w.points.size();
    for (std::size_t k = 0; k + 1 < n + (w.closed ? 1 : 0); ++k)
      if (segmentDistance(p, w.points[k], w.points[(k + 1) % n]) < radius)
        return cat("the robot starts at ", at(p), " m across world.walls[", i,
                   "] (the robot's body reaches ", formatNumber(radius), " m)");
  }
  if (world.map) return mapProblem(*world.map, world.map_file, p, radius);
  return "";
}

}  // namespace formsim
