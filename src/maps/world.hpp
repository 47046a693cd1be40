// The world in one place: what a scenario says about the static world (boxes, walls, a ROS
// map), and what is derived from it once when the scenario is loaded - the static geometry the
// physics gets, and the occupancy grid the lasers see and AMCL localises in. Knows nothing of
// Box2D: the simulation hands the geometry to physics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "maps/map_fields.hpp"
#include "maps/occupancy_map.hpp"

namespace formsim {

/// The static world as the scenario describes it.
struct WorldSpec {
  struct Box {
    Vec2 center = Vec2::Zero();
    Vec2 size = Vec2(1.0, 1.0);  ///< m
    double angle = 0.0;          ///< rad
  };
  struct Wall {
    std::vector<Vec2> points;
    bool closed = false;
  };
  std::vector<Box> boxes;
  std::vector<Wall> walls;  ///< polylines; a closed one is a polygon's outline
  bool robot_collisions = true;
  bool step_every_body = false;  ///< see PhysicsWorld::step
  /// Box2D's solver (physics.velocity_iterations, position_iterations, continuous).
  struct Solver {
    int velocity_iterations = 8;  ///< Box2D's recommended 8
    int position_iterations = 3;  ///< Box2D's recommended 3
    bool continuous = true;       ///< time of impact; robots are bullets
  };
  Solver solver;
  /// A ROS map (occupied cells become static geometry), when the scenario names one.
  std::shared_ptr<const OccupancyMap> map;
  std::string map_file;
};

/// Static bodies in the order they are created (the order is part of the determinism
/// fingerprint: Box2D's contact order follows body order): boxes, walls, then the occupied
/// cells of the map merged into rectangles.
struct StaticGeometry {
  std::vector<WorldSpec::Box> boxes;
  std::vector<WorldSpec::Wall> walls;
  std::vector<MapRectangle> map_rectangles;
};

/// What buildWorld() derives from a WorldSpec; immutable and shared by every run of a scenario.
struct World {
  StaticGeometry geometry;
  /// What lasers see and AMCL localises in: the ROS map, or the walls and boxes rasterised.
  /// Empty (no map, no caster) when nothing senses.
  MapFields sensing;
};

/// The sensing grid of a world given as geometry: 5 cm cells, 1 m beyond the walls and boxes.
inline constexpr double kRasterResolution = 0.05;  ///< m
inline constexpr double kRasterMargin = 1.0;       ///< m

/// Walls and box outlines rasterised at kRasterResolution with kRasterMargin: the sensing grid
/// of a world given as geometry rather than as a ROS map.
OccupancyMap rasterizeWorld(const WorldSpec& spec);
/// How many cells rasterizeWorld(spec) would allocate (a double: it may be far above any cap).
double rasterCells(const WorldSpec& spec);

/// The static geometry, and with `sensing` the sensing grid, its ray caster and its likelihood
/// fields, each built on first request (a raster of the walls included).
World buildWorld(const WorldSpec& spec, bool sensing);

}  // namespace formsim
