// Where a robot may start: not inside a box or across a wall, and on a ROS map inside the grid
// and clear of occupied cells. Box2D would otherwise push the robot out of the geometry on the
// first step (or, on a map, the laser would look at a world the robot is not in).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/spec.hpp"

namespace formsim {

/// What is wrong with `robot.start` in `world` ("" when nothing): the robot's inscribed circle
/// (radius min(length, width) / 2, which any footprint covers) must not meet a box or a wall
/// segment, and on a map the start must lie in the grid with no occupied cell within the circle.
std::string startProblem(const WorldSpec& world, const RobotSpec& robot);

/// Two robots whose bodies (length x width rectangles at their start poses) overlap, as indices
/// into `robots` (first < second); nullopt when none do. Bodies that only touch do not count.
/// Near-linear in the robot count: only robots in neighbouring cells of a grid are compared.
std::optional<std::pair<std::size_t, std::size_t>> overlappingStarts(
    const std::vector<RobotSpec>& robots);

}  // namespace formsim
