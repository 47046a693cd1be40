#include "scenario/formation_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/params.hpp"

namespace formsim {

namespace {

// The controller parameter a problem is reported at: the first of `names` the robot's
// controller has, else its type.
std::string controllerKey(const RobotSpec& r, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (r.controller_params.values().count(n)) return n;
  return "type";
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

}  // namespace

std::optional<FormationProblem> communicationProblem(
    const std::vector<RobotSpec>& robots, const std::vector<std::vector<std::string>>& listens) {
  const std::size_t n = robots.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index[robots[i].name] = i;
  // heard[i]: the members robot i hears (edges j -> i); names outside the graph carry nothing it
  // agrees on (a path-following leader does not take part in the agreement).
  std::vector<bool> member(n, false);
  for (std::size_t i = 0; i < n; ++i) member[i] = !listens[i].empty();
  std::vector<std::vector<std::size_t>> heard(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const std::string& name : listens[i])
      if (const auto it = index.find(name); it != index.end() && member[it->second])
        heard[i].push_back(it->second);
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < n; ++i)
    if (member[i]) members.push_back(i);
  if (members.empty()) return std::nullopt;
  const auto problemAt = [&](std::size_t i, std::string message) {
    return FormationProblem{i, "controller", controllerKey(robots[i], {"neighbours"}),
                            std::move(message)};
  };
  // Who learns from the sources: a fixed point over the edges, at most |members| rounds.
  const auto reached = [&](std::vector<bool> from) {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i : members) {
        if (from[i]) continue;
        for (std::size_t j : heard[i])
          if (from[j]) {
            from[i] = changed = true;
            break;
          }
      }
    }
    return from;
  };
  std::vector<bool> pinned(n, false);
  bool any_pinned = false;
  for (std::size_t i : members) any_pinned |= pinned[i] = !robots[i].leader.empty();
  if (any_pinned) {
    const std::vector<bool> informed = reached(pinned);
    for (std::size_t i : members)
      if (!informed[i])
        return problemAt(i,
                         "no robot with a leader reaches '" + robots[i].name +
                             "' through the communication graph (it hears " + joined(listens[i]) +
                             "): nothing tells it where the formation goes; give it a leader or a "
                             "neighbour that is reached");
    return std::nullopt;
  }
  // No leader: some robot must be heard, through others, by every one. Members reached from
  // the first are its group; a robot outside it never agrees with it.
  for (std::size_t root : members) {
    std::vector<bool> start(n, false);
    start[root] = true;
    const std::vector<bool> r = reached(start);
    if (std::all_of(members.begin(), members.end(), [&](std::size_t i) { return r[i]; }))
      return std::nullopt;
  }
  std::vector<bool> start(n, false);
  start[members.front()] = true;
  const std::vector<bool> r = reached(start);
  const auto apart =
      std::find_if(members.begin(), members.end(), [&](std::size_t i) { return !r[i]; });
  const std::size_t i = apart == members.end() ? members.back() : *apart;
  return problemAt(i,
                   "the communication graph is not connected: no robot is heard, even "
                   "through others, by every robot that listens ('" +
                       robots[i].name + "' never hears '" + robots[members.front()].name +
                       "'), and no robot has a leader, so the groups never agree");
}

std::optional<FormationProblem> overlappingPlaces(
    const std::vector<RobotSpec>& robots, const std::vector<std::optional<FormationGoal>>& goals) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < robots.size(); ++i) index[robots[i].name] = i;
  struct Place {
    std::size_t robot;
    Vec2 at;  // [along, left] from the leader, in its path frame
  };
  std::map<std::string, std::vector<Place>> by_leader;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotSpec& r = robots[i];
    if (r.leader.empty() || !goals[i]) continue;
    const FormationGoal& g = *goals[i];
    by_leader[r.leader].push_back(
        {i, g.kind == FormationGoal::Kind::kOffset ? g.offset : Vec2(-g.d_target, 0.0)});
  }
  const auto overlap = [&](std::size_t a, const Vec2& pa, std::size_t b, const Vec2& pb) {
    const VolksbotParams &ba = robots[a].body, &bb = robots[b].body;
    return std::abs(pa.x() - pb.x()) < 0.5 * (ba.length + bb.length) &&
           std::abs(pa.y() - pb.y()) < 0.5 * (ba.width + bb.width);
  };
  const auto problemAt = [&](std::size_t i, const std::string& message) {
    const RobotSpec& r = robots[i];
    if (r.formation)
      return FormationProblem{i, "formation",
                              r.formation->kind == "offset" ? "offset" : "along_track", message};
    return FormationProblem{
        i, "controller", controllerKey(r, {"place", "offset", "d_target", "l_target", "l1_target"}),
        message};
  };
  const auto show = [](const Vec2& p) {
    std::string s = "[";
    s += formatNumber(p.x());
    s += ", ";
    s += formatNumber(p.y());
    s += "]";
    return s;
  };
  for (const auto& [leader, places] : by_leader) {
    const auto l = index.find(leader);
    for (std::size_t k = 0; k < places.size(); ++k) {
      const Place& p = places[k];
      if (l != index.end() && overlap(p.robot, p.at, l->second, Vec2::Zero()))
        return problemAt(p.robot, "its place " + show(p.at) + " from '" + leader +
                                      "' puts its body on its leader's");
      for (std::size_t q = 0; q < k; ++q)
        if (overlap(p.robot, p.at, places[q].robot, places[q].at))
          return problemAt(p.robot, "its place " + show(p.at) + " from '" + leader +
                                        "' overlaps the place " + show(places[q].at) +
                                        " of robot '" + robots[places[q].robot].name +
                                        "': two bodies cannot hold them at once");
    }
  }
  return std::nullopt;
}

}  // namespace formsim
