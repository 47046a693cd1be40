#include "maps/world.hpp"

#include <functional>
#include <utility>

namespace formsim {

namespace {

std::vector<std::pair<Vec2, Vec2>> worldSegments(const WorldSpec& spec) {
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
  return segments;
}

}  // namespace

double rasterCells(const WorldSpec& spec) {
  return segmentGridCells(worldSegments(spec), kRasterResolution, kRasterMargin);
}

OccupancyMap rasterizeWorld(const WorldSpec& spec) {
  return makeMapFromSegments(worldSegments(spec), kRasterResolution, kRasterMargin);
}

World buildWorld(const WorldSpec& spec, bool sensing) {
  World w;
  w.geometry.boxes = spec.boxes;
  w.geometry.walls = spec.walls;
  if (spec.map) w.geometry.map_rectangles = mergeOccupiedRectangles(*spec.map);
  // A raster of the walls is made on first use: validation and runs without lasers never pay
  // for it.
  if (sensing)
    w.sensing =
        spec.map
            ? MapFields(spec.map)
            : MapFields(std::function<OccupancyMap()>([boxes = spec.boxes, walls = spec.walls] {
                WorldSpec s;
                s.boxes = boxes;
                s.walls = walls;
                return rasterizeWorld(s);
              }));
  return w;
}

}  // namespace formsim
