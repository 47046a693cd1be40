#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/loader.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kSource = FORMSIM_SOURCE_DIR;

struct Expectation {
  std::string message;
  int line = 0;
  std::vector<std::string> sets;  // the --set values of an `# args:` line
};

Expectation readExpectation(const fs::path& file) {
  std::ifstream in(file);
  Expectation e;
  std::string l;
  while (std::getline(in, l) && l.rfind("#", 0) == 0) {
    if (l.rfind("# expect: ", 0) == 0) e.message = l.substr(10);
    if (l.rfind("# line: ", 0) == 0) e.line = std::stoi(l.substr(8));
    if (l.rfind("# args: ", 0) == 0) {
      std::istringstream words(l.substr(8));
      for (std::string w, prev; words >> w; prev = w)
        if (prev == "--set") e.sets.push_back(w);
    }
  }
  return e;
}

// Every file in tests/data/invalid/scenario must fail with the message (and line) it states.
TEST(InvalidScenarios, EachGivesItsMessageFileAndLine) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/tests/data/invalid/scenario")) {
    if (entry.path().extension() != ".yaml") continue;
    const Expectation want = readExpectation(entry.path());
    ASSERT_FALSE(want.message.empty()) << entry.path() << " lacks '# expect:'";
    ControllerRegistry registry = builtinControllers();
    LoadOptions options;
    options.overrides = want.sets;
    try {
      loadScenario(entry.path().string(), options, registry);
      ADD_FAILURE() << entry.path() << " loaded without error";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(want.message), std::string::npos)
          << entry.path().filename() << "\n  got:  " << what << "\n  want: " << want.message;
      if (want.sets.empty()) {
        EXPECT_EQ(e.file(), entry.path().string()) << what;
      }
      if (want.line > 0) {
        EXPECT_EQ(e.line(), want.line) << what;
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(Scenarios, EveryShippedScenarioValidates) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ControllerRegistry registry = builtinControllers();
    EXPECT_NO_THROW(loadScenario(entry.path().string(), {}, registry)) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(Overrides, SetReplacesValuesAndIsRecorded) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = {"robots.solo.controller.speed=0.25", "seed=9", "robots.solo.start=[1, 2, 0.5]"};
  const ScenarioSpec s = loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry);
  EXPECT_DOUBLE_EQ(s.robots[0].controller_params.number("speed"), 0.25);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_DOUBLE_EQ(s.robots[0].start.y, 2.0);
  // The resolved YAML holds overrides and filled-in defaults.
  EXPECT_NE(s.resolved_yaml.find("speed: 0.25"), std::string::npos) << s.resolved_yaml;
  EXPECT_NE(s.resolved_yaml.find("ticks_per_rev: 36271"), std::string::npos);
}

TEST(Overrides, SeedOptionWins) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.seed = 77;
  EXPECT_EQ(loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry).seed, 77u);
}

TEST(Overrides, BadSetIsReportedAsComingFromTheCommandLine) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = {"robots.solo.controller.sped=0.25"};
  try {
    loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key(), "robots.solo.controller.sped");
    EXPECT_NE(std::string(e.what()).find("did you mean 'speed'"), std::string::npos);
  }
  o.overrides = {"novalue"};
  EXPECT_THROW(loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry), ConfigError);
  o.overrides = {"robots.solo.start.x=1"};  // start is a list, not a map
  EXPECT_THROW(loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry), ConfigError);
}

TEST(Scenarios, MissingFileIsAConfigError) {
  ControllerRegistry registry = builtinControllers();
  EXPECT_THROW(loadScenario("/no/such/scenario.yaml", {}, registry), ConfigError);
}

}  // namespace
}  // namespace formsim

namespace formsim {
namespace {

TEST(AmclScenario, Nav2ParameterBlockPastesUnchanged) {
  // A block as in a nav2 params file: ROS plumbing keys are accepted, the nav2 initial_pose
  // map form is read, the filter parameters keep their nav2 names.
  const std::string file = testing::TempDir() + "/nav2_paste.yaml";
  std::ofstream(file) << "world: {map: " << kSource << "/scenarios/maps/lab.yaml}\n"
                      << "robots:\n  solo:\n    start: [0, 0, 0]\n    localization: amcl\n"
                      << "    laser: {beams: 61}\n    path: {type: line}\n"
                      << "    controller: {type: giovanni}\n    amcl:\n"
                      << "      alpha1: 0.2\n      base_frame_id: base_footprint\n"
                      << "      global_frame_id: map\n      odom_frame_id: odom\n"
                      << "      scan_topic: scan\n      tf_broadcast: true\n"
                      << "      transform_tolerance: 1.0\n      set_initial_pose: true\n"
                      << "      initial_pose: {x: 0.5, y: -0.25, z: 0.0, yaw: 0.1}\n"
                      << "      max_particles: 2000\n      min_particles: 500\n"
                      << "      laser_model_type: likelihood_field\n";
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec s = loadScenario(file, {}, registry);
  ASSERT_TRUE(s.robots[0].amcl.has_value());
  EXPECT_DOUBLE_EQ(s.robots[0].amcl->initial_pose.x, 0.5);
  EXPECT_DOUBLE_EQ(s.robots[0].amcl->initial_pose.theta, 0.1);
  EXPECT_EQ(s.robots[0].amcl->params.max_particles, 2000);
  LoadOptions typo;
  typo.overrides = {"robots.solo.amcl.z_hitt=0.5"};
  EXPECT_THROW(loadScenario(file, typo, registry), ConfigError);
}

TEST(AmclScenario, AmclWithoutALaserNamesTheKey) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = {"robots.solo.localization=amcl"};
  try {
    loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("amcl needs a laser"), std::string::npos) << e.what();
  }
}

TEST(AmclScenario, BadMapIsReportedWithTheScenarioKey) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = {"world.map=/no/such/map.yaml"};
  try {
    loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "world.map");
    EXPECT_NE(std::string(e.what()).find("map file not found"), std::string::npos);
  }
}

TEST(Validation, BuildsNoSensingGrid) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = {"robots.solo.laser={}"};
  const ScenarioSpec s = loadScenario(kSource + "/scenarios/eight_single.yaml", o, registry);
  EXPECT_FALSE(s.built_world.sensing.gridBuilt());
  EXPECT_NE(s.built_world.sensing.caster(), nullptr);
}

TEST(Validation, RobotsNamedByKeysInFileOrderWithTheirResolvedYaml) {
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec s =
      loadScenario(kSource + "/scenarios/eight_distance.yaml", LoadOptions{}, registry);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].name, "leader");
  EXPECT_EQ(s.robots[1].name, "follower");
  const YAML::Node resolved = YAML::Load(s.resolved_yaml);
  EXPECT_EQ(resolved["robots"]["follower"]["leader"].as<std::string>(), "leader");
  EXPECT_TRUE(resolved["robots"]["leader"]["body"]["length"].IsDefined());
}

}  // namespace
}  // namespace formsim
