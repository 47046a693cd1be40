// The loader from text and from a parsed tree: the same spec and run as from the file, errors at
// the original file and line, a parsed tree that loads leave unchanged; withStarts against the
// same starts given by --set; the robot-name rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kSource = FORMSIM_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> shippedScenarios() {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(kSource + "/scenarios"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// A short run of the spec: its hash covers every recorded value and metric.
std::uint64_t runHash(const ScenarioSpec& spec, const ControllerRegistry& registry) {
  ScenarioSpec s = spec;
  s.max_ticks = std::min<std::uint64_t>(s.max_ticks, 30);
  return runScenario(s, registry).hash();
}

ConfigError errorOf(const ParsedScenario& scenario, const LoadOptions& options = {}) {
  ControllerRegistry registry = builtinControllers();
  try {
    loadScenario(scenario, options, registry);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << scenario.file << " loaded without error";
  return ConfigError("", 0, "", "");
}

TEST(LoaderSources, TextAndTreeGiveTheFilesSpecAndRunForEveryShippedScenario) {
  int n = 0;
  for (const std::string& file : shippedScenarios()) {
    SCOPED_TRACE(file);
    ControllerRegistry registry = builtinControllers();
    const ScenarioSpec from_file = loadScenario(file, {}, registry);
    const ScenarioSpec from_text = loadScenario(parseScenarioText(slurp(file), file), {}, registry);
    const ParsedScenario tree = parseScenarioFile(file);
    const ScenarioSpec from_tree = loadScenario(tree, {}, registry);
    const ScenarioSpec again = loadScenario(tree, {}, registry);
    for (const ScenarioSpec* s : {&from_text, &from_tree, &again}) {
      EXPECT_EQ(s->resolved_yaml, from_file.resolved_yaml);
      EXPECT_EQ(s->source_file, from_file.source_file);
      EXPECT_EQ(s->name, from_file.name);
    }
    const std::uint64_t hash = runHash(from_file, registry);
    EXPECT_EQ(runHash(from_text, registry), hash);
    EXPECT_EQ(runHash(from_tree, registry), hash);
    ++n;
  }
  EXPECT_GE(n, 10);
}

TEST(LoaderSources, OverridesOnATreeEqualThemOnTheFileAndLeaveTheTreeAlone) {
  const std::string file = kSource + "/scenarios/eight_offset.yaml";
  LoadOptions set;
  set.overrides = {"robots.follower.controller.speed=0.25", "duration=3",
                   "robots.extra={start: [3, -3, 0], path: {type: line}, "
                   "controller: {type: leader}}"};
  ControllerRegistry registry = builtinControllers();
  const ParsedScenario tree = parseScenarioFile(file);
  const ScenarioSpec changed = loadScenario(tree, set, registry);
  EXPECT_EQ(changed.resolved_yaml, loadScenario(file, set, registry).resolved_yaml);
  EXPECT_EQ(changed.robots.size(), 3u);
  // The tree the overrides were applied to was a copy.
  const ScenarioSpec plain = loadScenario(tree, {}, registry);
  EXPECT_EQ(plain.resolved_yaml, loadScenario(file, {}, registry).resolved_yaml);
  EXPECT_EQ(plain.robots.size(), 2u);
  EXPECT_EQ(runHash(plain, registry), runHash(loadScenario(file, {}, registry), registry));
}

const char* const kUnknownKeyAtLine7 =
    "name: t\n"
    "robots:\n"
    "  solo:\n"
    "    start: [0, 0, 0]\n"
    "    path: {type: line}\n"
    "    controller:\n"
    "      type: leader\n"
    "      sped: 0.3\n";

TEST(LoaderSources, ErrorsFromTextNameTheGivenFileAndTheTextsLine) {
  const ConfigError e = errorOf(parseScenarioText(kUnknownKeyAtLine7, "given/name.yaml"));
  EXPECT_EQ(e.file(), "given/name.yaml");
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "robots.solo.controller.sped");
  try {
    parseScenarioText("robots:\n  solo: [1, 2\n", "bad.yaml");
    ADD_FAILURE() << "a syntax error parsed";
  } catch (const ConfigError& s) {
    EXPECT_EQ(s.file(), "bad.yaml");
    EXPECT_GT(s.line(), 1);
  }
}

// An override makes the loader read a copy of the tree: the copy's errors still carry the
// original lines (YAML::Clone's copy would say line 0).
TEST(LoaderSources, ErrorsFromAnOverriddenTreeKeepTheFilesLines) {
  const fs::path file = fs::path(testing::TempDir()) / "formsim_loader_lines.yaml";
  std::ofstream(file) << kUnknownKeyAtLine7;
  const ParsedScenario tree = parseScenarioFile(file.string());
  LoadOptions set;
  set.overrides = {"duration=2", "robots.solo.start=[1, 0, 0]"};
  const ConfigError e = errorOf(tree, set);
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "robots.solo.controller.sped");
  // Whatever the override, the tree gives the error the file gives.
  for (const std::string& o : {std::string("robots.solo.controller={type: leader, sped: 1}"),
                               std::string("robots.solo.controller.type=nosuch")}) {
    set.overrides = {o};
    ControllerRegistry registry = builtinControllers();
    std::string from_file;
    try {
      loadScenario(file.string(), set, registry);
    } catch (const ConfigError& f) {
      from_file = f.what();
    }
    EXPECT_EQ(std::string(errorOf(tree, set).what()), from_file) << o;
    EXPECT_NE(from_file.find(":"), std::string::npos);
  }
  fs::remove(file);
}

// withStarts is what an ensemble member is: it must equal loading the same starts by --set,
// down to the AMCL initial pose the file leaves to the start (every component, or some).
TEST(WithStarts, EqualsTheSameStartsGivenBySet) {
  struct Case {
    std::string file;
    std::vector<std::string> sets;
  };
  const std::string amcl = kSource + "/scenarios/eight_offset_amcl.yaml";
  const std::vector<Case> cases = {
      {kSource + "/scenarios/eight_offset.yaml", {}},
      {amcl, {}},
      {amcl, {"robots.leader.amcl.initial_pose={x: 0.01, yaw: 0.02}"}},
      {amcl, {"robots.leader.amcl.initial_pose=[0.01, -0.02, 0.03]"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file + (c.sets.empty() ? "" : " " + c.sets[0]));
    ControllerRegistry registry = builtinControllers();
    LoadOptions base;
    base.overrides = c.sets;
    const ScenarioSpec spec = loadScenario(c.file, base, registry);
    std::vector<Pose2> starts;
    LoadOptions moved = base;
    for (const RobotSpec& r : spec.robots) {
      starts.push_back({r.start.x + 1e-4, r.start.y - 3e-5, r.start.theta});
      char text[160];
      std::snprintf(text, sizeof text, "robots.%s.start=[%.17g, %.17g, %.17g]", r.name.c_str(),
                    starts.back().x, starts.back().y, starts.back().theta);
      moved.overrides.push_back(text);
    }
    const ScenarioSpec by_set = loadScenario(c.file, moved, registry);
    const ScenarioSpec by_spec = withStarts(spec, starts);
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      const RobotSpec &a = by_spec.robots[i], &b = by_set.robots[i];
      EXPECT_EQ(a.start.x, b.start.x);
      EXPECT_EQ(a.start.y, b.start.y);
      EXPECT_EQ(a.start.theta, b.start.theta);
      ASSERT_EQ(a.amcl.has_value(), b.amcl.has_value());
      if (a.amcl) {
        EXPECT_EQ(a.amcl->initial_pose.x, b.amcl->initial_pose.x) << a.name;
        EXPECT_EQ(a.amcl->initial_pose.y, b.amcl->initial_pose.y) << a.name;
        EXPECT_EQ(a.amcl->initial_pose.theta, b.amcl->initial_pose.theta) << a.name;
      }
    }
    EXPECT_EQ(runHash(by_spec, registry), runHash(by_set, registry));
    EXPECT_NE(runHash(by_spec, registry), runHash(spec, registry));
  }
}

TEST(WithStarts, RefusesAStartMovedOntoAnotherRobot) {
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec spec = loadScenario(kSource + "/scenarios/platoon_10.yaml", {}, registry);
  ASSERT_TRUE(spec.world.robot_collisions);
  std::vector<Pose2> starts;
  for (const RobotSpec& r : spec.robots) starts.push_back(r.start);
  EXPECT_NO_THROW(withStarts(spec, starts));
  starts[1] = starts[0];
  try {
    withStarts(spec, starts);
    ADD_FAILURE() << "two robots at one start";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "robots." + spec.robots[1].name + ".start");
  }
}

TEST(RobotNames, TheRule) {
  for (const std::string& good :
       std::vector<std::string>{"a", "_", "leader", "f_1", "r-07", "A9", std::string(64, 'x')})
    EXPECT_TRUE(isValidRobotName(good)) << good << ": " << robotNameProblem(good);
  for (const std::string& bad :
       std::vector<std::string>{"", "a/b", "r.1", "q\"x", "1r", "-r", "a b", "r\xc3\xb6", "a\tb",
                                "a=b", "a:b", "a\\b", std::string(65, 'x')})
    EXPECT_FALSE(isValidRobotName(bad)) << bad;
  EXPECT_NE(robotNameProblem("a/b").find("[A-Za-z_][A-Za-z0-9_-]*"), std::string::npos);
}

}  // namespace
}  // namespace formsim
