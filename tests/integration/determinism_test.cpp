// Determinism three ways: two runs identical, two simulations in lockstep, and a golden hash
// of a reference run that must hold in Debug, Release and sanitizer builds.
#include <gtest/gtest.h>

#include <cstdio>

#include "scenario_runs.hpp"
#include "sim/simulation.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;

TEST(Determinism, TwoRunsGiveIdenticalResults) {
  const ScenarioSpec spec = loadShipped("eight_single");
  const RunResult a = runScenario(spec, builtinControllers());
  const RunResult b = runScenario(spec, builtinControllers());
  ASSERT_EQ(a.time, b.time);
  for (std::size_t i = 0; i < a.robots.size(); ++i)
    for (std::size_t s = 0; s < a.robots[i].series.size(); ++s)
      ASSERT_EQ(a.robots[i].series[s].data, b.robots[i].series[s].data);
  EXPECT_EQ(a.hash(), b.hash());
}

TEST(Determinism, LockstepSimulationsStayBitIdentical) {
  const ScenarioSpec spec = loadShipped("eight_single");
  Simulation a(spec, builtinControllers()), b(spec, builtinControllers());
  while (!a.done()) {
    a.step();
    b.step();
    ASSERT_EQ(a.truePose(0), b.truePose(0)) << "tick " << a.tick();
    ASSERT_EQ(a.odometry(0), b.odometry(0)) << "tick " << a.tick();
  }
  EXPECT_TRUE(b.done());
}

TEST(Determinism, SeedChangesTheNoiseButNotTheSetup) {
  const RunResult a = runScenario(loadShipped("eight_single", {"seed=1"}), builtinControllers());
  const RunResult b = runScenario(loadShipped("eight_single", {"seed=2"}), builtinControllers());
  EXPECT_NE(a.hash(), b.hash());
}

// runScenario and the sweep take the result (the series moved out); it must be what result()
// copies, every opt-in series included: scans, particle clouds, contact and waiting events.
TEST(Determinism, TakenResultEqualsTheCopiedOne) {
  const ScenarioSpec spec = loadShipped(
      "eight_offset_amcl", {"duration=3", "robots.leader.amcl.record_particles=25",
                            "robots.follower.amcl.record_particles=25", "record.events=true"});
  Simulation sim(spec, builtinControllers());
  sim.run();
  const RunResult copied = sim.result();
  const RunResult taken = sim.takeResult();
  ASSERT_EQ(copied.robots.size(), taken.robots.size());
  for (std::size_t i = 0; i < copied.robots.size(); ++i) {
    const RobotResult &c = copied.robots[i], &t = taken.robots[i];
    ASSERT_EQ(c.series.size(), t.series.size());
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      EXPECT_EQ(c.series[s].name, t.series[s].name);
      EXPECT_EQ(c.series[s].data, t.series[s].data) << c.series[s].name;
    }
    ASSERT_TRUE(c.particle_clouds && t.particle_clouds);
    EXPECT_GT(t.particle_clouds->samples(), 0u);
    EXPECT_EQ(c.particle_clouds->pose, t.particle_clouds->pose);
    EXPECT_EQ(c.particle_clouds->weight, t.particle_clouds->weight);
    EXPECT_EQ(c.contact_time, t.contact_time);
    EXPECT_EQ(c.waiting, t.waiting);
  }
  EXPECT_EQ(copied.hash(), taken.hash());
}

// A scan only AMCL reads casts only AMCL's beams (in the closed lab every beam returns, so the
// others' noise draws are known without them); a recorded scan casts all. The filter, and so
// every series but the scans themselves, must not tell the difference.
TEST(Determinism, RecordingTheScansChangesNothingTheFilterSees) {
  const std::vector<std::string> base = {"duration=25"};
  std::vector<std::string> recorded = base;
  recorded.push_back("robots.leader.laser.record=true");
  recorded.push_back("robots.follower.laser.record=true");
  const RunResult a = runScenario(loadShipped("eight_offset_amcl", base), builtinControllers());
  const RunResult b = runScenario(loadShipped("eight_offset_amcl", recorded), builtinControllers());
  ASSERT_EQ(a.time, b.time);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  std::size_t compared = 0;
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].find("scan"), nullptr);
    ASSERT_NE(b.robots[i].find("scan"), nullptr);
    for (const Series& s : a.robots[i].series) {
      const Series* t = b.robots[i].find(s.name);
      ASSERT_NE(t, nullptr) << s.name;
      EXPECT_EQ(s.data, t->data) << a.robots[i].name << " " << s.name;
      ++compared;
    }
    EXPECT_EQ(a.robots[i].metrics, b.robots[i].metrics);
  }
  EXPECT_GE(compared, 10u);
}

// The reference run's fingerprint. A deliberate change to the simulation updates it (the test
// prints the new value); an accidental one - a float transform at -O2, a reordered draw - fails.
constexpr std::uint64_t kGoldenEightSingle = 0x7d167ca2c0370c48ULL;

TEST(Determinism, GoldenHashOfTheReferenceRun) {
  const RunResult r = runScenario(loadShipped("eight_single"), builtinControllers());
  char actual[32];
  std::snprintf(actual, sizeof actual, "0x%016llxULL", static_cast<unsigned long long>(r.hash()));
  EXPECT_EQ(r.hash(), kGoldenEightSingle) << "actual hash: " << actual;
}

// The hash covers every metric, so a metric added moves it. Without the metrics issue 24 added
// (robot_collisions and control_effort for every robot; eight_single has no follower for
// formation_error_rms and _max) the run is the one whose hash was 0xa4b7a4dfb49839a6 before
// them: the new metrics changed what is measured, not what was simulated.
TEST(Determinism, TheMetricsAddedLaterMovedNothingElse) {
  RunResult r = runScenario(loadShipped("eight_single"), builtinControllers());
  for (RobotResult& robot : r.robots)
    for (const char* added :
         {"robot_collisions", "control_effort", "localization_error_rms_whole",
          "localization_error_max_whole", "localization_error_p95_whole", "heading_error_rms_whole",
          "localization_error_final", "heading_error_final"})  // the last six: issue 26's
      ASSERT_EQ(robot.metrics.erase(added), 1u) << added;
  EXPECT_EQ(r.hash(), 0xa4b7a4dfb49839a6ULL);
}

// Issue 26 added, for every robot that localizes (eight_single's odometry), the error over the
// whole run and at its end; without them the run is the one whose hash was 0x70f50e0713bc4a39.
TEST(Determinism, TheWholeRunAndFinalLocalizationErrorsMovedNothingElse) {
  RunResult r = runScenario(loadShipped("eight_single"), builtinControllers());
  for (RobotResult& robot : r.robots)
    for (const char* added : {"localization_error_rms_whole", "localization_error_max_whole",
                              "localization_error_p95_whole", "heading_error_rms_whole",
                              "localization_error_final", "heading_error_final"})
      ASSERT_EQ(robot.metrics.erase(added), 1u) << added;
  EXPECT_EQ(r.hash(), 0x70f50e0713bc4a39ULL);
}

}  // namespace
}  // namespace formsim
