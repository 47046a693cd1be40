#include "scenario/start_check.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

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
