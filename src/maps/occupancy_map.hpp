// Occupancy grids in the ROS convention (nav_msgs/OccupancyGrid): row-major cells, row 0 at the
// bottom, values 0 = free, 100 = occupied, -1 = unknown (scale/raw maps may hold 1..99 too).
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/pose.hpp"

namespace formsim {

/// The most cells a grid may have, for a ROS map or a rasterised world: 4e7 cells is a 316 m
/// square at 5 cm. Once lasers and AMCL use a grid it costs about 9 bytes a cell (the grid, the
/// ray caster's float per cell, a likelihood field's float per cell) plus 9 more while a field's
/// distance transform runs, so the cap keeps one map under about 0.7 GB; without it a typo in a
/// PGM header or a wall 1 km away would take many gigabytes or never finish.
inline constexpr double kMaxGridCells = 4e7;

/// A planar occupancy grid. A value type: copy it freely, it holds no references.
struct OccupancyMap {
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;

  double resolution = 0.05;        ///< cell edge length, m (typical 0.05)
  Pose2 origin;                    ///< world pose of the lower-left corner of cell (0, 0)
  int width = 0;                   ///< cells along the map's x axis
  int height = 0;                  ///< cells along the map's y axis
  std::vector<std::int8_t> cells;  ///< width * height values, index = y * width + x

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(cx);
  }
  std::int8_t at(int cx, int cy) const { return cells[index(cx, cy)]; }
  /// Occupied means exactly 100 and free exactly 0, as nav2 AMCL converts the grid.
  bool occupied(int cx, int cy) const { return at(cx, cy) == kOccupied; }
  bool free(int cx, int cy) const { return at(cx, cy) == kFree; }

  /// A world point in the map frame (metres, axes of the origin pose, from cell (0,0)'s corner).
  Vec2 worldToMap(const Vec2& p) const { return rotate(p - origin.position(), -origin.theta); }
  /// A map-frame point (metres) in the world.
  Vec2 mapToWorld(const Vec2& m) const { return origin.position() + rotate(m, origin.theta); }
  /// The world position of a cell's centre.
  Vec2 cellCenter(int cx, int cy) const {
    return mapToWorld({(cx + 0.5) * resolution, (cy + 0.5) * resolution});
  }
  /// The cell that contains a world point (may be outside the grid; check with inside()).
  std::pair<int, int> worldToCell(const Vec2& p) const {
    const Vec2 m = worldToMap(p);
    return {static_cast<int>(std::floor(m.x() / resolution)),
            static_cast<int>(std::floor(m.y() / resolution))};
  }
};

/// An axis-aligned rectangle in the map frame, expressed in the world: centre (m), full size
/// (m) along the map's axes, and the map's yaw (0 for every ROS map in practice).
struct MapRectangle {
  Vec2 center;
  Vec2 size;
  double angle = 0.0;
};

/// Covers exactly the occupied cells with few rectangles, for static physics bodies: maximal
/// runs along each row, then runs with the same [x0, x1) in consecutive rows are merged into one
/// rectangle. The result is a disjoint cover; O(cells).
std::vector<MapRectangle> mergeOccupiedRectangles(const OccupancyMap& map);

/// The number of cells makeMapFromSegments would allocate (a double, so it cannot overflow).
double segmentGridCells(const std::vector<std::pair<Vec2, Vec2>>& segments, double resolution,
                        double margin);

/// Rasterises wall segments (world coordinates, m) into a grid: every cell a segment passes
/// through is occupied, every other cell free. The grid spans the segments' bounding box plus
/// `margin` (m) on each side, with yaw 0. Throws std::invalid_argument on resolution <= 0 or no
/// segments, or on a grid of more than kMaxGridCells.
OccupancyMap makeMapFromSegments(const std::vector<std::pair<Vec2, Vec2>>& segments,
                                 double resolution, double margin);

}  // namespace formsim
