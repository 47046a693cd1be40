// Issue 24: the barrier-certificate safety filter by simulation. Robots whose paths cross come
// closer than the safe distance (and collide) without the filter and never with it, over seeds
// of encoder noise and network jitter and loss; far apart the filter changes no command; boxed
// in it brakes, and the run records that it did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;

constexpr int kSeeds = 10;

ScenarioSpec fromText(const std::string& text, const std::vector<std::string>& overrides = {}) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = overrides;
  return loadScenario(parseScenarioText(text, "safety_filter_test.yaml"), o, registry);
}

// Two path followers on perpendicular lines through the origin, due there at the same time.
std::string crossing(bool filter, const std::string& network) {
  const std::string f = filter ? "    safety_filter: {type: barrier, safe_distance: 1.0}\n" : "";
  return "name: crossing\nduration: 25\nnetwork: " + network +
         "\n"
         "robots:\n"
         "  east:\n"
         "    start: [-4, 0, 0]\n"
         "    encoders: {noise_density: 0.00055}\n"
         "    path: {type: line, from: [-4, 0], to: [4, 0]}\n"
         "    controller: {type: giovanni, speed: 0.4}\n" +
         f +
         "  north:\n"
         "    start: [0, -4, 1.5707963267948966]\n"
         "    encoders: {noise_density: 0.00055}\n"
         "    path: {type: line, from: [0, -4], to: [0, 4]}\n"
         "    controller: {type: giovanni, speed: 0.4}\n" +
         f;
}

struct Approach {
  double closest = std::numeric_limits<double>::infinity();  // between look-ahead points, m
  // The same between the points the robots believe in (their odometry), and the largest
  // odometry error of any robot: the filter keeps what the robots believe.
  double closest_believed = std::numeric_limits<double>::infinity();
  double localization_error = 0.0;
  double contacts = 0.0;
  double braked = 0.0;  // ticks braked, summed over the robots
};

// Steps a run to its end; the closest approach of two look-ahead points (l = 0.05 m) over every
// pair and tick, from the true poses and from the odometry (every robot here localises by it).
Approach run(const ScenarioSpec& spec) {
  Simulation sim(spec, builtinControllers());
  Approach a;
  const auto ahead = [](const Pose2& p) {
    return Vec2(p.x + 0.05 * std::cos(p.theta), p.y + 0.05 * std::sin(p.theta));
  };
  std::vector<Vec2> at(sim.robotCount()), believed(sim.robotCount());
  while (!sim.done()) {
    sim.step();
    for (std::size_t i = 0; i < at.size(); ++i) {
      at[i] = ahead(sim.truePose(i));
      believed[i] = ahead(sim.odometry(i));
      a.localization_error = std::max(a.localization_error, (at[i] - believed[i]).norm());
    }
    for (std::size_t i = 0; i < at.size(); ++i)
      for (std::size_t j = i + 1; j < at.size(); ++j) {
        a.closest = std::min(a.closest, (at[i] - at[j]).norm());
        a.closest_believed = std::min(a.closest_believed, (believed[i] - believed[j]).norm());
      }
  }
  const RunResult r = sim.result();
  for (const RobotResult& rr : r.robots) {
    a.contacts += rr.metrics.at("collisions");
    if (rr.metrics.count("filter_braked")) a.braked += rr.metrics.at("filter_braked");
  }
  return a;
}

// The announcements are 5-8 ticks old (and 5 % lost); the filter carries them forward along the
// announced command, but a neighbour's turn or slowdown since then is unknown, and the wheels'
// acceleration limit lags the command: a few centimetres of tolerance on what the robots
// believe. The truth may be closer by the two robots' odometry errors.
constexpr double kDelayTolerance = 0.03;

void expectSafe(const Approach& with, int seed) {
  EXPECT_GE(with.closest_believed, 1.0 - kDelayTolerance) << "seed " << seed;
  EXPECT_GE(with.closest, 1.0 - kDelayTolerance - 2.0 * with.localization_error) << "seed " << seed;
  EXPECT_LT(with.localization_error, 0.1) << "seed " << seed;
  EXPECT_EQ(with.contacts, 0.0) << "seed " << seed;
}
constexpr const char* kJitteryNetwork = "{latency: 5, jitter: 3, loss: 0.05}";

// Over the seeds: the pair of runs `make(seed)` gives (with the filter, without) comes closer than
// `without_below` and touches without it, and keeps the safe distance with it.
void expectSafeOverSeeds(const char* what, double without_below,
                         const std::function<std::pair<ScenarioSpec, ScenarioSpec>(int)>& make) {
  double worst_with = std::numeric_limits<double>::infinity(), worst_without = 0.0;
  double worst_believed = worst_with;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto [with_spec, without_spec] = make(seed);
    const Approach with = run(with_spec);
    const Approach without = run(without_spec);
    EXPECT_LT(without.closest, without_below) << "seed " << seed;
    EXPECT_GT(without.contacts, 0.0) << "seed " << seed;
    expectSafe(with, seed);
    worst_with = std::min(worst_with, with.closest);
    worst_believed = std::min(worst_believed, with.closest_believed);
    worst_without = std::max(worst_without, without.closest);
  }
  std::printf(
      "%s, %d seeds: closest approach without filter at most %.3f m, with at least %.3f m "
      "(believed %.3f m)\n",
      what, kSeeds, worst_without, worst_with, worst_believed);
}

TEST(SafetyFilter, CrossingPathFollowersCollideWithoutAndKeepTheirDistanceWith) {
  expectSafeOverSeeds("crossing", 0.6, [](int seed) {
    const std::string s = "seed=" + std::to_string(seed);
    return std::make_pair(fromText(crossing(true, kJitteryNetwork), {s}),
                          fromText(crossing(false, kJitteryNetwork), {s}));
  });
}

TEST(SafetyFilter, AntipodalSwapOfEightKeepsTheSafeDistance) {
  expectSafeOverSeeds("swap8", 1.0, [](int seed) {
    ScenarioSpec with_spec =
        loadShipped("swap8_barrier",
                    {"seed=" + std::to_string(seed), "robots.r0.encoders.noise_density=0.00055",
                     "robots.r3.encoders.noise_density=0.00055"});
    with_spec.record_every = 100;
    ScenarioSpec without_spec = with_spec;
    for (RobotSpec& r : without_spec.robots) r.safety_filter.reset();
    return std::make_pair(with_spec, without_spec);
  });
}

TEST(SafetyFilter, ChangesNoCommandWhenRobotsAreFarApart) {
  const std::string text =
      "duration: 12\nnetwork: {latency: 3, jitter: 2}\nrobots:\n"
      "  a:\n    start: [0, 0, 0]\n    encoders: {noise_density: 0.00055}\n"
      "    path: {type: line, from: [0, 0], to: [4, 0]}\n"
      "    controller: {type: giovanni, speed: 0.4}\n"
      "    __FILTER__\n"
      "  b:\n    start: [0, 3, 0]\n    encoders: {noise_density: 0.00055}\n"
      "    path: {type: eight, radius: 1.0}\n"
      "    controller: {type: giovanni, speed: 0.3}\n"
      "    __FILTER__\n";
  const auto with_filter = [&](const std::string& f) {
    std::string t = text;
    for (std::size_t at; (at = t.find("__FILTER__")) != std::string::npos;) t.replace(at, 10, f);
    return fromText(t);
  };
  const ScenarioSpec plain = with_filter("localization: odometry");
  const ScenarioSpec filtered =
      with_filter("safety_filter: {type: barrier, safe_distance: 1.0, range: 1.5}");
  Simulation p(plain, builtinControllers()), f(filtered, builtinControllers());
  std::uint64_t ticks = 0;
  while (!p.done()) {
    ASSERT_FALSE(f.done());
    p.step();
    f.step();
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_EQ(p.command(i), f.command(i)) << "tick " << ticks << " robot " << i;
      ASSERT_EQ(p.truePose(i), f.truePose(i)) << "tick " << ticks << " robot " << i;
    }
    ++ticks;
  }
  EXPECT_GT(ticks, 1000u);
  const RunResult r = f.result();
  EXPECT_EQ(metric(r, "a", "filter_active"), 0.0);
  EXPECT_EQ(metric(r, "b", "filter_brakes"), 0.0);
}

// b starts between a and c, inside the safe distance of both: moving away from one approaches
// the other, so b's QP has no solution and it brakes; a and c back away, and b drives on.
TEST(SafetyFilter, BoxedInBrakesAndTheRunRecordsIt) {
  const std::string text =
      "duration: 6\nnetwork: {latency: 1}\nrobots:\n"
      "  a:\n    start: [-0.9, 0, 0]\n    localization: truth\n"
      "    path: {type: line, from: [-0.9, 0], to: [6, 0]}\n"
      "    controller: {type: giovanni, speed: 0.2}\n"
      "    safety_filter: {type: barrier}\n"
      "  b:\n    start: [0, 0, 0]\n    localization: truth\n"
      "    path: {type: line, from: [0, 0], to: [6, 0]}\n"
      "    controller: {type: giovanni, speed: 0.2}\n"
      "    safety_filter: {type: barrier}\n"
      "  c:\n    start: [0.9, 0, 3.141592653589793]\n    localization: truth\n"
      "    path: {type: line, from: [0.9, 0], to: [-6, 0]}\n"
      "    controller: {type: giovanni, speed: 0.2}\n"
      "    safety_filter: {type: barrier}\n";
  ScenarioSpec spec = fromText(text);
  spec.record_every = 1;
  Simulation sim(spec, builtinControllers());
  bool braked = false;
  while (!sim.done()) {
    sim.step();
    if (sim.tick() >= 3 && sim.tick() < 10 && sim.command(1) == Twist{}) braked = true;
  }
  EXPECT_TRUE(braked);
  const RunResult r = sim.result();
  EXPECT_GE(metric(r, "b", "filter_brakes"), 1.0);
  EXPECT_GT(metric(r, "b", "filter_braked"), 0.0);
  EXPECT_GT(metric(r, "a", "filter_active"), 0.0);
  // The series: state 2 (braked) at some tick, with the controller's command beside it.
  const RobotResult& b = r.robots[1];
  const auto it = std::find_if(b.series.begin(), b.series.end(),
                               [](const Series& s) { return s.name == "safety_filter"; });
  ASSERT_NE(it, b.series.end());
  ASSERT_EQ(it->cols, 3u);
  bool recorded = false;
  for (std::size_t k = 0; k + 2 < it->data.size(); k += 3)
    recorded = recorded || (it->data[k] == 2.0 && it->data[k + 1] > 0.0);
  EXPECT_TRUE(recorded);
}

}  // namespace
}  // namespace formsim
