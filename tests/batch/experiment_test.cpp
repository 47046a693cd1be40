// Experiment files: ranges, expansion order, seeds, strict validation and the hash.
#include "batch/experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/config_error.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;

const std::string kBase = std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_single.yaml";

std::string writeExperiment(const std::string& name, const std::string& body) {
  const std::string path = testing::TempDir() + "/formsim_exp_" + name + ".yaml";
  std::ofstream(path) << "base: " << kBase << "\n" << body;
  return path;
}

Experiment load(const std::string& path, ExperimentOptions o = {}) {
  ControllerRegistry registry = builtinControllers();
  return loadExperiment(path, o, registry);
}

std::string errorOf(const std::string& path) {
  try {
    ControllerRegistry registry = builtinControllers();
    const Experiment x = loadExperiment(path, {}, registry);
    loadCombinations(x, registry);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Range, FloatSafeCountsAndValues) {
  EXPECT_EQ(rangeValues(0.40, 0.20, -0.05).size(), 5u);
  EXPECT_EQ(rangeValues(0.40, 0.10, -0.05).size(), 7u);
  EXPECT_EQ(rangeValues(0.0, 1.0, 0.1).size(), 11u);
  EXPECT_EQ(rangeValues(1.0, 1.0, 0.5).size(), 1u);
  EXPECT_THROW(rangeValues(0.0, 1.0, 0.3), std::invalid_argument);   // does not land on stop
  EXPECT_THROW(rangeValues(0.0, 1.0, 0.0), std::invalid_argument);   // zero step
  EXPECT_THROW(rangeValues(0.0, 1.0, -0.1), std::invalid_argument);  // points away
  EXPECT_THROW(rangeValues(0.0, 1.0, 1e-8), std::invalid_argument);  // 10^8 values
  EXPECT_THROW(rangeValues("0", "1e300", "1"), std::invalid_argument);
  EXPECT_THROW(rangeValues("0", "1", "0x1p-3"), std::invalid_argument);  // not a decimal
}

// Every value is the double of the decimal literal it stands for, not start + i * step in
// binary floating point (0.40 - 0.05 = 0.35000000000000003).
TEST(Range, ValuesAreTheDoublesOfTheDecimalsWritten) {
  using V = std::vector<double>;
  EXPECT_EQ(rangeValues("0.40", "0.10", "-0.05"), (V{0.40, 0.35, 0.30, 0.25, 0.20, 0.15, 0.10}));
  EXPECT_NE(0.40 - 0.05, 0.35);  // what the test guards against
  EXPECT_EQ(rangeValues("0.4", "0.1", "-0.05"), rangeValues("0.40", "0.10", "-0.050"));
  EXPECT_EQ(rangeValues("0", "1", "0.1"),
            (V{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}));
  EXPECT_EQ(rangeValues("0.2", "0.3", "0.05"), (V{0.2, 0.25, 0.3}));
  EXPECT_EQ(rangeValues("1e-3", "5e-3", "1e-3"), (V{0.001, 0.002, 0.003, 0.004, 0.005}));
  EXPECT_EQ(rangeValues("2.5E-1", "1", "0.25"), (V{0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(rangeValues("1e6", "1000000.3", "0.1"), (V{1e6, 1000000.1, 1000000.2, 1000000.3}));
  EXPECT_EQ(rangeValues("1", "10", "3"), (V{1, 4, 7, 10}));  // integer axes stay integers
  EXPECT_EQ(rangeValues("-1.5", "1.5", "+1.5"), (V{-1.5, 0.0, 1.5}));
  // Through zero by a negative step: 0.3 - 3 * 0.1 is +0, not a tiny remainder or -0.
  const V down = rangeValues("0.3", "-0.3", "-0.1");
  EXPECT_EQ(down, (V{0.3, 0.2, 0.1, 0.0, -0.1, -0.2, -0.3}));
  EXPECT_FALSE(std::signbit(down[3]));
  // A rounded step reaches stop within rounding: stop is included as written.
  EXPECT_EQ(rangeValues("0", "1", "0.333333333333"), (V{0.0, 0.333333333333, 0.666666666666, 1.0}));
  // The double overload reads each number as its shortest decimal.
  EXPECT_EQ(rangeValues(0.40, 0.10, -0.05), rangeValues("0.4", "0.1", "-0.05"));
  EXPECT_EQ(rangeValues("5", "5", "1e-300"), V{5.0});
}

TEST(Range, AnAxisInAnExperimentRunsAndStoresTheDecimalsWritten) {
  const Experiment x = load(writeExperiment(
      "decimal",
      "sweep:\n  grid:\n    robots.solo.controller.speed: {start: 0.40, stop: 0.20, "
      "step: -0.05}\n"));
  ASSERT_EQ(x.combinationCount(), 5u);
  const std::vector<double> expected = {0.40, 0.35, 0.30, 0.25, 0.20};
  ControllerRegistry registry = builtinControllers();
  const std::vector<ScenarioSpec> specs = loadCombinations(x, registry);
  for (std::size_t c = 0; c < expected.size(); ++c) {
    const SweepValue v = x.values(c)[0];
    EXPECT_EQ(v.number, expected[c]) << c;
    EXPECT_EQ(v.text, exactText(expected[c])) << c;
    EXPECT_EQ(x.overrides(c).back(), "robots.solo.controller.speed=" + exactText(expected[c]));
    // The value the run uses, and the one its resolved scenario records.
    EXPECT_EQ(specs[c].robots[0].controller_params.number("speed"), expected[c]) << c;
  }
  EXPECT_EQ(x.values(1)[0].text, "0.35");
  EXPECT_NE(specs[1].resolved_yaml.find("speed: 0.35\n"), std::string::npos)
      << specs[1].resolved_yaml;
  EXPECT_EQ(specs[1].resolved_yaml.find("0.35000000000000003"), std::string::npos);
  EXPECT_NE(x.resolved_yaml.find("[0.4, 0.35, 0.3, 0.25, 0.2]"), std::string::npos)
      << x.resolved_yaml;
}

TEST(Range, ErrorsNameTheStepLine) {
  const std::string away =
      writeExperiment("away",
                      "sweep:\n  grid:\n    robots.solo.controller.speed: {start: 0.2, stop: 0.4, "
                      "step: -0.05}\n");
  EXPECT_NE(errorOf(away).find("points away from stop 0.4"), std::string::npos) << errorOf(away);
  const std::string huge =
      writeExperiment("huge",
                      "sweep:\n  grid:\n    robots.solo.controller.speed: {start: 0.1, stop: 0.5, "
                      "step: 1e-9}\n");
  EXPECT_NE(errorOf(huge).find("more than 10^7 values"), std::string::npos) << errorOf(huge);
  EXPECT_NE(errorOf(huge).find(huge + ":4:"), std::string::npos) << errorOf(huge);
}

TEST(Expansion, GridLastAxisFastestSeedsInnermost) {
  const Experiment x =
      load(writeExperiment("grid",
                           "sweep:\n  grid:\n"
                           "    robots.solo.controller.speed: [0.2, 0.3]\n"
                           "    robots.solo.controller.h: {start: 2, stop: 3, step: 0.5}\n"
                           "seeds: 2\n"));
  ASSERT_EQ(x.combinationCount(), 6u);
  ASSERT_EQ(x.runCount(), 12u);
  EXPECT_EQ(x.sweptKeys(),
            (std::vector<std::string>{"robots.solo.controller.speed", "robots.solo.controller.h"}));
  // index = (speed * 3 + h) * 2 + seed
  const RunPoint p7 = x.point(7);
  EXPECT_EQ(p7.combination, 3u);
  EXPECT_EQ(p7.seed, 2u);
  const std::vector<SweepValue> v = x.values(3);
  EXPECT_EQ(v[0].number, 0.3);
  EXPECT_EQ(v[1].number, 2.0);
  EXPECT_EQ(x.values(2)[1].number, 3.0);
  EXPECT_EQ(x.point(0).seed, 1u);
  EXPECT_EQ(x.overrides(5).back(), "robots.solo.controller.h=3");
}

TEST(Expansion, ZipPairsInsideGridAndExplicitSeeds) {
  const Experiment x = load(writeExperiment("zip",
                                            "sweep:\n  grid:\n"
                                            "    robots.solo.controller.beta: [2.2, 2.4]\n"
                                            "  zip:\n"
                                            "    robots.solo.controller.speed: [0.2, 0.25, 0.3]\n"
                                            "    robots.solo.controller.h: [2.0, 2.5, 3.0]\n"
                                            "seeds: [7, 3]\n"));
  ASSERT_EQ(x.combinationCount(), 6u);
  EXPECT_EQ(x.seeds, (std::vector<std::uint64_t>{7, 3}));
  const std::vector<SweepValue> v = x.values(4);  // beta 2.4, zip pair 1
  EXPECT_EQ(v[0].number, 2.4);
  EXPECT_EQ(v[1].number, 0.25);
  EXPECT_EQ(v[2].number, 2.5);
  EXPECT_EQ(x.point(9).seed, 3u);
  ExperimentOptions o;
  o.seeds = 4;
  EXPECT_EQ(load(writeExperiment("zip2", "seeds: [7, 3]\n"), o).runCount(), 4u);
}

TEST(Validation, ErrorsNameFileLineAndKey) {
  const std::string typo = writeExperiment("typo", "sweeep:\n  grid: {}\n");
  EXPECT_EQ(errorOf(typo).rfind(typo + ":2: key 'sweeep'", 0), 0u) << errorOf(typo);
  EXPECT_NE(errorOf(typo).find("did you mean 'sweep'"), std::string::npos) << errorOf(typo);

  const std::string step = writeExperiment(
      "step",
      "sweep:\n  grid:\n    robots.solo.controller.speed: {start: 0.1, stop: 0.3, step: 0.15}\n");
  EXPECT_NE(errorOf(step).find(":4: key 'sweep.grid.robots.solo.controller.speed.step'"),
            std::string::npos)
      << errorOf(step);

  // A swept key the scenario does not know is reported at the axis, with a suggestion.
  const std::string key =
      writeExperiment("key",
                      "set:\n  duration: 2\n"
                      "sweep:\n  grid:\n    robots.solo.controller.sped: [0.2]\n");
  EXPECT_NE(errorOf(key).find(key + ":6: key 'robots.solo.controller.sped'"), std::string::npos)
      << errorOf(key);
  EXPECT_NE(errorOf(key).find("did you mean 'speed'"), std::string::npos) << errorOf(key);

  // A value out of range in one combination fails before any run, naming the combination.
  const std::string range =
      writeExperiment("range", "sweep:\n  grid:\n    robots.solo.controller.speed: [0.2, -5]\n");
  EXPECT_NE(errorOf(range).find(range + ":4:"), std::string::npos) << errorOf(range);
  EXPECT_NE(errorOf(range).find("speed=-5"), std::string::npos) << errorOf(range);

  const std::string zip =
      writeExperiment("zipbad",
                      "sweep:\n  zip:\n    robots.solo.controller.speed: [0.2, 0.3]\n"
                      "    robots.solo.controller.h: [2.0]\n");
  EXPECT_NE(errorOf(zip).find("equal lengths"), std::string::npos) << errorOf(zip);

  const std::string robot =
      writeExperiment("robot", "break:\n  metrics:\n    - {metric: sollo/collisions, above: 0}\n");
  EXPECT_NE(errorOf(robot).find("did you mean 'solo'"), std::string::npos) << errorOf(robot);
  EXPECT_NE(errorOf(robot).find(":4:"), std::string::npos) << errorOf(robot);
}

TEST(Hash, CoversTheResolvedExperimentNotItsSpelling) {
  const Experiment a = load(writeExperiment(
      "h1",
      "sweep:\n  grid:\n    robots.solo.controller.speed: {start: 0.2, stop: 0.3, step: 0.1}\n"));
  const Experiment b = load(
      writeExperiment("h2", "sweep:\n  grid:\n    robots.solo.controller.speed: [0.2, 0.3]\n"));
  // The range's 0.2 + 0.1 is the decimal 0.3, not the double 0.30000000000000004.
  const Experiment c = load(writeExperiment(
      "h3", "sweep:\n  grid:\n    robots.solo.controller.speed: [0.2, 0.30000000000000004]\n"));
  // The names differ (file stems), so compare the same file with and without a change.
  EXPECT_NE(a.resolved_yaml, c.resolved_yaml);
  EXPECT_EQ(a.resolved_yaml.substr(a.resolved_yaml.find("base:")),
            b.resolved_yaml.substr(b.resolved_yaml.find("base:")));
  ExperimentOptions o;
  o.sets = {"duration=3"};
  const std::string path = writeExperiment("h4", "seeds: 2\n");
  EXPECT_EQ(load(path).hash, load(path).hash);
  EXPECT_NE(load(path).hash, load(path, o).hash);
  EXPECT_EQ(load(path).hashHex().size(), 16u);
}

// The base is read and parsed once, in loadExperiment: the combinations come from that tree, so
// they load the same with the file gone (before, each combination read the file again).
TEST(Combinations, LoadFromTheBaseParsedOnceNotFromTheFile) {
  const std::string base = testing::TempDir() + "/formsim_exp_once_base.yaml";
  fs::copy_file(kBase, base, fs::copy_options::overwrite_existing);
  const std::string path = testing::TempDir() + "/formsim_exp_once.yaml";
  std::ofstream(path) << "base: " << base << "\nset:\n  duration: 2\nsweep:\n  grid:\n"
                      << "    robots.solo.controller.speed: [0.2, 0.3]\n"
                      << "    robots.solo.controller.h: [2.0, 3.0, 4.0]\n";
  ControllerRegistry registry = builtinControllers();
  const Experiment x = loadExperiment(path, {}, registry);
  const std::vector<ScenarioSpec> before = loadCombinations(x, registry);
  fs::remove(base);
  const std::vector<ScenarioSpec> after = loadCombinations(x, registry);
  ASSERT_EQ(after.size(), 6u);
  for (std::size_t c = 0; c < after.size(); ++c) {
    EXPECT_EQ(after[c].resolved_yaml, before[c].resolved_yaml) << c;
    EXPECT_EQ(loadCombination(x, c, registry).resolved_yaml, before[c].resolved_yaml) << c;
  }
  EXPECT_NE(after[0].resolved_yaml, after[5].resolved_yaml);
}

// The values checked before the first run: every value of every axis once, not the product.
TEST(Combinations, ValueCombinationsHoldEverySweptValueOnce) {
  const Experiment x = load(writeExperiment(
      "values",
      "sweep:\n  grid:\n    robots.solo.controller.speed: [0.2, 0.25, 0.3]\n"
      "    robots.solo.controller.h: [2.0, 3.0]\n  zip:\n    duration: [1, 2, 3, 4]\n"
      "    robots.solo.controller.every: [1, 2, 3, 4]\n"));
  ASSERT_EQ(x.combinationCount(), 24u);
  const std::vector<std::size_t> c = valueCombinations(x);
  EXPECT_EQ(c.size(), 1u + 2u + 1u + 3u);
  const std::vector<std::string> keys = x.sweptKeys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    std::set<std::string> seen;
    for (std::size_t i : c) seen.insert(x.values(i)[k].text);
    const SweepAxis& axis = k < x.grid.size() ? x.grid[k] : x.zip[k - x.grid.size()];
    EXPECT_EQ(seen.size(), axis.values.size()) << keys[k];
  }
  // Each checked combination differs from the first in one axis (or the zip group) only.
  for (std::size_t i : c) {
    std::size_t differ = 0;
    for (std::size_t k = 0; k < 3; ++k) differ += x.values(i)[k].text != x.values(0)[k].text;
    EXPECT_LE(differ, 1u) << i;
  }
}

// A bad value anywhere in an axis fails before any run, though only some combinations hold it.
TEST(Combinations, ABadValueOfALaterAxisIsFoundByTheValueCheck) {
  const std::string path =
      writeExperiment("late_bad",
                      "sweep:\n  grid:\n    robots.solo.controller.speed: [0.2, 0.25, 0.3]\n"
                      "    robots.solo.controller.h: [2.0, 3.0, -1]\n");
  ControllerRegistry registry = builtinControllers();
  const Experiment x = loadExperiment(path, {}, registry);
  try {
    checkSweptValues(x, registry);
    ADD_FAILURE() << "h = -1 passed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("robots.solo.controller.h=-1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace formsim
