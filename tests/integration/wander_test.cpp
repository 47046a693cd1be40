// The wander controller by simulation (issue 12): its walk repeats with the seed, its laser
// avoidance keeps a crowded box nearly free of contacts, and without a laser it still walks.
#include <gtest/gtest.h>

#include <bit>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/generate_command.hpp"
#include "control/wander_controller.hpp"
#include "scenario/loader.hpp"
#include "sensors/laser.hpp"
#include "sim/simulation.hpp"

namespace formsim {
namespace {

std::string writeSwarm(const std::string& stem, std::size_t robots, std::size_t beams,
                       double duration) {
  cli::GenerateOptions o;
  o.kind = "swarm";
  o.robots = robots;
  o.laser_beams = beams;
  o.duration = duration;
  const std::string path = ::testing::TempDir() + stem + ".yaml";
  std::ofstream(path) << cli::generateScenario(o);
  return path;
}

ScenarioSpec load(const std::string& file, ControllerRegistry& registry,
                  std::vector<std::string> sets = {}) {
  LoadOptions o;
  o.overrides = std::move(sets);
  return loadScenario(file, o, registry);
}

double total(const RunResult& r, const std::string& metric) {
  double sum = 0.0;
  for (const RobotResult& rr : r.robots) sum += rr.metrics.at(metric);
  return sum;
}

TEST(Wander, TheSameSeedRepeatsTheTrajectoryBitForBit) {
  ControllerRegistry registry = builtinControllers();
  const std::string file = writeSwarm("det", 4, 24, 20.0);
  const ScenarioSpec spec = load(file, registry);
  Simulation a(spec, registry), b(spec, registry);
  while (!a.done()) {
    a.step();
    b.step();
    for (std::size_t i = 0; i < spec.robots.size(); ++i)
      ASSERT_EQ(a.truePose(i), b.truePose(i)) << "robot " << i << " tick " << a.tick();
  }
  // Another run seed draws another walk: the robots end elsewhere.
  const ScenarioSpec other = load(file, registry, {"seed=2"});
  Simulation c(other, registry);
  while (!c.done()) c.step();
  for (std::size_t i = 0; i < spec.robots.size(); ++i)
    EXPECT_GT((a.truePose(i).position() - c.truePose(i).position()).norm(), 0.1) << i;
}

TEST(Wander, TheLaserKeepsACrowdedBoxNearlyFreeOfContacts) {
  // 20 robots 1.5 m apart in a 9.5 m walled square for 60 s, five seeds each: blind, the walk
  // runs into walls and neighbours and pushes against them; with a 24-beam ring read every tick
  // it turns away first.
  ControllerRegistry registry = builtinControllers();
  const std::string with_laser = writeSwarm("laser", 20, 24, 60.0);
  const std::string blind = writeSwarm("blind", 20, 0, 60.0);
  double contacts_laser = 0.0, contacts_blind = 0.0, travelled_laser = 0.0;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::vector<std::string> set = {"seed=" + std::to_string(seed)};
    const RunResult l = runScenario(load(with_laser, registry, set), registry);
    const RunResult b = runScenario(load(blind, registry, set), registry);
    contacts_laser += total(l, "collisions");
    contacts_blind += total(b, "collisions");
    travelled_laser += total(l, "distance_travelled");
  }
  std::printf("contacts over 5 seeds: %.0f with laser, %.0f without\n", contacts_laser,
              contacts_blind);
  EXPECT_GT(contacts_blind, 200.0);  // the box is crowded enough to tell
  EXPECT_LT(contacts_laser, 0.05 * contacts_blind);
  // Avoiding is not standing still: 100 robot-runs of 60 s at 0.3 m/s could cover 1,800 m.
  EXPECT_GT(travelled_laser, 0.8 * 100 * 60 * 0.3);
}

// Counts the scans a wander controller is handed.
class ScanCountingWander : public WanderController {
 public:
  explicit ScanCountingWander(std::shared_ptr<int> scans) : scans_(std::move(scans)) {}
  void compute(const Observation& obs, ControlOutput& out) override {
    if (obs.scan != nullptr) ++*scans_;
    WanderController::compute(obs, out);
  }

 private:
  std::shared_ptr<int> scans_;
};

TEST(Wander, WithoutALaserItWalksAndIsNeverHandedAScan) {
  auto scans = std::make_shared<int>(0);
  ControllerRegistry registry;
  ControllerInfo info = WanderController::info();
  info.create = [scans] { return std::make_unique<ScanCountingWander>(scans); };
  registry.add(info);
  const RunResult blind = runScenario(load(writeSwarm("one", 1, 0, 10.0), registry), registry);
  EXPECT_EQ(*scans, 0);
  EXPECT_GT(blind.robots[0].metrics.at("distance_travelled"), 2.0);  // 10 s at 0.3 m/s
  // The same robot with a laser read every tick gets one scan per control step.
  const RunResult seeing = runScenario(load(writeSwarm("one_l", 1, 24, 10.0), registry), registry);
  EXPECT_EQ(*scans, 1000);
  EXPECT_GT(seeing.robots[0].metrics.at("distance_travelled"), 2.0);
}

// The laser sees only the robots within its reach (found through a grid of the robots'
// positions): every recorded scan of a crowd equals the scan cast against every other robot.
TEST(LaserCulling, ScansEqualScansAgainstEveryRobot) {
  ControllerRegistry registry = builtinControllers();
  const std::string file = writeSwarm("cull", 80, 24, 3.0);
  std::vector<std::string> sets = {"record.every=1"};
  const std::vector<std::size_t> watched = {0, 17, 41, 79};
  for (std::size_t k : watched) {
    sets.push_back("robots.r" + std::to_string(k) + ".laser.record=true");
    sets.push_back("robots.r" + std::to_string(k) + ".laser.range_max=2.5");
  }
  const ScenarioSpec spec = load(file, registry, sets);
  Simulation sim(spec, registry);
  std::vector<std::vector<Pose2>> poses;  // at each tick's sense phase
  while (!sim.done()) {
    std::vector<Pose2> now;
    for (std::size_t i = 0; i < spec.robots.size(); ++i) now.push_back(sim.truePose(i));
    poses.push_back(std::move(now));
    sim.step();
  }
  const RunResult result = sim.result();
  std::size_t compared = 0, saw_robots = 0;
  for (std::size_t k : watched) {
    const RobotSpec& rs = spec.robots[k];
    const Series* scans = result.robots[k].find("scan");
    ASSERT_NE(scans, nullptr);
    ASSERT_EQ(scans->rows(), poses.size());
    LaserScanner reference(*rs.laser, spec.built_world.sensing.caster(), 0);
    for (std::size_t t = 0; t < poses.size(); ++t) {
      std::vector<Footprint> everyone;
      for (std::size_t j = 0; j < spec.robots.size(); ++j)
        if (j != k)
          everyone.push_back({poses[t][j], spec.robots[j].body.length, spec.robots[j].body.width});
      const LaserScan walls_only = reference.scan(poses[t][k]);
      const LaserScan want = reference.scan(poses[t][k], everyone);
      for (std::size_t b = 0; b < want.ranges.size(); ++b) {
        ASSERT_EQ(scans->data[t * scans->cols + b], want.ranges[b])
            << "robot " << k << " tick " << t << " beam " << b;
        saw_robots += want.ranges[b] < walls_only.ranges[b];
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, watched.size() * poses.size() * 24);
  EXPECT_GT(saw_robots, compared / 10) << "the scans must see other robots to test anything";
}

// A tick prepares the other robots' bodies for the lasers either all at once (where a quarter
// of the robots or more read their scans) or each at the first scan that sees it. One robot's
// recorded scans are the same bits both ways: giovanni robots on their circles do not read
// their lasers, so recording the others' scans changes nothing else.
TEST(SwarmLaser, ARobotsScansAreTheSameWhetherFewOrManyRobotsScan) {
  cli::GenerateOptions o;
  o.kind = "swarm";
  o.robots = 16;
  o.controller = "giovanni";
  o.laser_beams = 24;
  o.duration = 8.0;
  const std::string file = ::testing::TempDir() + "circles_laser.yaml";
  std::ofstream(file) << cli::generateScenario(o);
  ControllerRegistry registry = builtinControllers();
  std::vector<std::string> all;
  for (int i = 0; i < 16; ++i) all.push_back("robots.r" + std::to_string(i) + ".laser.record=true");
  const RunResult few =
      runScenario(load(file, registry, {"robots.r5.laser.record=true"}), registry);
  const RunResult many = runScenario(load(file, registry, all), registry);
  const Series* a = few.robots[5].find("scan");
  const Series* b = many.robots[5].find("scan");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->data.size(), b->data.size());
  std::size_t robots_seen = 0;
  for (std::size_t k = 0; k < a->data.size(); ++k) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a->data[k]), std::bit_cast<std::uint64_t>(b->data[k]))
        << "value " << k;
    robots_seen += a->data[k] < 3.0;  // the walls are farther: another robot's body
  }
  EXPECT_GT(robots_seen, 1000u);
  EXPECT_EQ(few.robots[0].find("scan"), nullptr);
}

}  // namespace
}  // namespace formsim
