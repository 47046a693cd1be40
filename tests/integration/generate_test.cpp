// `formsim generate` (issue 12): every kind loads at 1, 10 and 1,000 robots, the big swarm's
// robots stand apart, the shipped scenarios are what their header command writes, bad flags
// are exit 2 naming the flag; and the platoon's string-stability metrics are finite.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/generate_command.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"
#include "support/run_cli.hpp"

namespace formsim {
namespace {

using Result = testing_support::CliResult;
Result run(const std::string& args) { return testing_support::runCli(args); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

ScenarioSpec loadText(const std::string& text, const std::string& stem) {
  const std::string path = ::testing::TempDir() + stem + ".yaml";
  std::ofstream(path) << text;
  ControllerRegistry registry = builtinControllers();
  return loadScenario(path, LoadOptions{}, registry);
}

cli::GenerateOptions options(const std::string& kind, std::size_t robots) {
  cli::GenerateOptions o;
  o.kind = kind;
  o.robots = robots;
  return o;
}

TEST(Generate, EveryKindLoadsAtOneTenAndAThousandRobots) {
  for (const std::string kind : {"swarm", "platoon", "v"})
    for (std::size_t n : {1u, 10u, 1000u}) {
      cli::GenerateOptions o = options(kind, n);
      const ScenarioSpec spec = loadText(cli::generateScenario(o), kind + std::to_string(n));
      EXPECT_EQ(spec.robots.size(), n) << kind;
      if (kind == "swarm") {
        o.controller = "giovanni";
        o.laser_beams = 24;
        EXPECT_EQ(loadText(cli::generateScenario(o), "g" + std::to_string(n)).robots.size(), n);
      }
    }
}

TEST(Generate, AThousandRobotsStandApart) {
  // Centre distance above the box's diagonal (0.78 m): no two bodies can touch at any heading;
  // and the giovanni robots' circles keep the same distance between robots on neighbouring
  // circles at every point of them.
  for (const std::string controller : {"wander", "giovanni"}) {
    cli::GenerateOptions o = options("swarm", 1000);
    o.controller = controller;
    const ScenarioSpec spec = loadText(cli::generateScenario(o), controller);
    double closest = INFINITY;
    for (std::size_t i = 0; i < spec.robots.size(); ++i)
      for (std::size_t j = i + 1; j < spec.robots.size(); ++j)
        closest = std::min(
            closest, (spec.robots[i].start.position() - spec.robots[j].start.position()).norm());
    EXPECT_GT(closest, 0.79) << controller;
  }
  for (const std::string kind : {"platoon", "v"}) {
    const ScenarioSpec spec = loadText(cli::generateScenario(options(kind, 1000)), kind);
    double closest = INFINITY;
    for (std::size_t i = 0; i < spec.robots.size(); ++i)
      for (std::size_t j = i + 1; j < spec.robots.size(); ++j)
        closest = std::min(
            closest, (spec.robots[i].start.position() - spec.robots[j].start.position()).norm());
    EXPECT_GT(closest, 0.79) << kind;
  }
}

TEST(Generate, TheShippedScenariosAreWhatTheirHeaderCommandWrites) {
  for (const char* name : {"platoon_10", "platoon_50", "v_formation"}) {
    const std::string shipped =
        slurp(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    ASSERT_EQ(shipped.rfind("# formsim generate ", 0), 0u) << name;
    const std::string command = shipped.substr(2, shipped.find('\n') - 2);
    const std::string out = ::testing::TempDir() + name + ".yaml";
    const Result r = run(command.substr(std::string("formsim ").size()) + " -o " + out);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(slurp(out), shipped) << name << ": regenerate it with `" << command << " -o ...`";
  }
}

TEST(Generate, BadFlagsAreExitTwoNamingTheFlag) {
  const std::string out = ::testing::TempDir() + "bad.yaml";
  const std::pair<std::string, std::string> cases[] = {
      {"swarm --robots 0", "--robots"},
      {"swarm --robots -3", "--robots"},
      {"swarm --robots 1e3", "--robots"},
      {"swarm --robots 10 --laser 1", "--laser"},
      {"swarm --robots 10 --laser 24 --every 0", "--every"},
      {"swarm --robots 10 --controller leader", "--controller"},
      {"swarm --robots 10 --spacing 0.5", "--spacing"},
      {"swarm --robots 10 --controller giovanni --spacing 1.5", "--spacing"},
      {"swarm --robots 10 --duration nan", "--duration"},
      {"swarm --robots 10 --seed -1", "--seed"},
      {"swarm --robots 50000 --laser 24", "--robots"},  // beyond the laser's 316 m grid
      {"platoon --robots 10 --laser 24", "--laser"},
      {"v --robots 10 --dx -1", "--dx"},
      {"v --robots 10 --dx 0.1 --dy 0.1", "--dx"},
  };
  for (const auto& [args, flag] : cases) {
    const Result r = run("generate " + args + " -o " + out);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(flag), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  // An existing file is kept without --force.
  ASSERT_EQ(run("generate swarm --robots 2 -o " + out).code, 0);
  const Result again = run("generate swarm --robots 3 -o " + out);
  EXPECT_EQ(again.code, 2) << again.out;
  EXPECT_NE(slurp(out).find("name: swarm_2"), std::string::npos);
  EXPECT_EQ(run("generate swarm --robots 3 --force -o " + out).code, 0);
  EXPECT_NE(slurp(out).find("name: swarm_3"), std::string::npos);
}

TEST(Generate, ThePlatoonsStringStabilityMetricsAreFiniteDownTheChain) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  const ScenarioSpec spec =
      loadScenario(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/platoon_10.yaml", o, registry);
  const RunResult r = runScenario(spec, registry);
  ASSERT_EQ(r.robots.size(), 10u);
  EXPECT_EQ(r.robots[1].metrics.count("error_peak_amplification"), 0u);  // r0 holds no formation
  for (std::size_t k = 2; k < 10; ++k) {
    const MetricMap& m = r.robots[k].metrics;
    const MetricMap& leader = r.robots[k - 1].metrics;
    const double peak = m.at("error_peak_amplification");
    EXPECT_TRUE(std::isfinite(peak)) << k;
    // The chain holds its spacing: each peak within a few times its leader's, and no collision.
    EXPECT_GT(peak, 0.2) << k;
    EXPECT_LT(peak, 5.0) << k;
    // The peak ratio is no rms ratio: a different number (the same only by accident).
    EXPECT_NE(peak, m.at("error_amplification")) << k;
    EXPECT_EQ(m.at("collisions"), 0.0) << k;
    EXPECT_GT(leader.at("time_in_formation"), 0.5) << k;
  }
}

}  // namespace
}  // namespace formsim
