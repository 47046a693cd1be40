// Checks across robots that need their configured controllers: a communication graph over
// which a formation can agree, and places that two bodies can hold at once. The loader turns
// a problem into a ConfigError at the robot's key; a run would otherwise only drift or collide.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/formation_goal.hpp"
#include "sim/spec.hpp"

namespace formsim {

/// What is wrong, and where: robots[robot], at `section`.`key` ("controller" or "formation").
struct FormationProblem {
  std::size_t robot = 0;
  std::string section;
  std::string key;
  std::string message;
};

/// `listens[i]`: the robots robot i's controller hears besides its leader (Controller::
/// listensTo). The robots that listen to anyone form a graph over which they agree (consensus):
/// with a leader among them, every one must be reached from a robot with a leader; without, they
/// must be one group in which some robot is heard, through others, by every one (Ren & Beard's
/// spanning tree). The problem names the first robot that cannot learn what the others agree on.
std::optional<FormationProblem> communicationProblem(
    const std::vector<RobotSpec>& robots, const std::vector<std::vector<std::string>>& listens);

/// `goals[i]`: the formation robot i is judged against (robots.<name>.formation, else its
/// controller's). Two followers of one leader, or a follower and its leader, whose bodies would
/// overlap in their places (length x width, both facing along the leader's path) cannot both
/// hold them. Only with robot collisions on, as for starts.
std::optional<FormationProblem> overlappingPlaces(
    const std::vector<RobotSpec>& robots, const std::vector<std::optional<FormationGoal>>& goals);

}  // namespace formsim
