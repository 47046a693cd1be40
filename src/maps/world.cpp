#include "maps/world.hpp"

#include <utility>

namespace formsim {

OccupancyMap rasterizeWorld(const WorldSpec& spec) {
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (const WorldSpec::Wall& wall : spec.walls)
    for (std::size_t i = 0; i + 1 < wall.points.size() + (wall.closed ? 1 : 0); ++i)
      segments.emplace_back(wall.points[i], wall.points[(i + 1) % wall.points.size()]);
  for (const WorldSpec::Box& b : spec.boxes) {
    const Vec2 h = 0.5 * b.size;
    const Vec2 c[4] = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
    for (int k = 0; k < 4; ++k)
      segments.emplace_back(b.center + rotate(c[k], b.angle),
                            b.center + rotate(c[(k + 1) % 4], b.angle));
  }
  // An empty world still gets a (tiny) grid, so a laser in it sees nothing rather than failing.
  if (segments.empty()) segments.emplace_back(Vec2(-0.05, 0.0), Vec2(0.05, 0.0));
  return makeMapFromSegments(segments, 0.05, 1.0);
}

World buildWorld(const WorldSpec& spec, bool sensing) {
  World w;
  w.geometry.boxes = spec.boxes;
  w.geometry.walls = spec.walls;
  if (spec.map) w.geometry.map_rectangles = mergeOccupiedRectangles(*spec.map);
  if (sensing)
    w.sensing =
        MapFields(spec.map ? spec.map : std::make_shared<const OccupancyMap>(rasterizeWorld(spec)));
  return w;
}

}  // namespace formsim
