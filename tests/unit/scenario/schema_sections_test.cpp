// The scenario reader goes through the parameter structs' schemas: defaults come from the
// structs, every number has a finite range, errors name file, line and key.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "control/distance_follower.hpp"
#include "control/giovanni_controller.hpp"
#include "scenario/loader.hpp"

namespace formsim {
namespace {

const std::string kSource = FORMSIM_SOURCE_DIR;

std::string writeScenario(const std::string& name, const std::string& robot_extra,
                          const std::string& top_extra = "") {
  const std::string file = testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(file) << top_extra << "robots:\n  solo:\n    start: [0, 0, 0]\n"
                      << "    path: {type: line}\n"
                      << "    controller: {type: giovanni}\n"
                      << robot_extra;
  return file;
}

ConfigError loadError(const std::string& file, const std::vector<std::string>& sets = {}) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = sets;
  try {
    loadScenario(file, o, registry);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << file << " loaded without error";
  return ConfigError("", 0, "", "");
}

TEST(GiovanniDefaults, AStructBuiltInCodeEqualsAScenarioOmittingTheKeys) {
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec s = loadScenario(writeScenario("omit", ""), {}, registry);
  const GiovanniParams from_file = GiovanniParams::schema().from(s.robots[0].controller_params);
  const GiovanniParams in_code;
  EXPECT_EQ(from_file.speed, in_code.speed);
  EXPECT_EQ(from_file.gains.h, in_code.gains.h);
  EXPECT_EQ(from_file.gains.beta, in_code.gains.beta);
  EXPECT_EQ(from_file.gains.min_distance, in_code.gains.min_distance);
  EXPECT_EQ(from_file.gains.lookahead, in_code.gains.lookahead);
  // The law's own defaults are the scenario's: e_min 0.05 m, lookahead 0.3 m.
  EXPECT_EQ(GiovanniGains{}.min_distance, 0.05);
  EXPECT_EQ(GiovanniGains{}.lookahead, 0.3);
}

TEST(SectionDefaults, BodyAndEncodersComeFromTheStructs) {
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec s = loadScenario(writeScenario("body_defaults", ""), {}, registry);
  const VolksbotParams body;
  EXPECT_EQ(s.robots[0].body.wheel_radius, body.wheel_radius);
  EXPECT_EQ(s.robots[0].body.max_wheel_speed, body.max_wheel_speed);
  EXPECT_EQ(s.robots[0].encoders.ticks_per_rev, EncoderParams{}.ticks_per_rev);
  EXPECT_NE(s.resolved_yaml.find("wheel_radius: 0.125"), std::string::npos) << s.resolved_yaml;
}

TEST(Ranges, NanInfAndHugeAreRejectedWithFileLineAndKey) {
  const std::string file = writeScenario("nan", "    body: {mass: .nan}\n");
  ConfigError e = loadError(file);
  EXPECT_EQ(e.key(), "robots.solo.body.mass");
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(std::string(e.what()).find("must be finite"), std::string::npos) << e.what();

  e = loadError(writeScenario("inf", "    encoders: {noise_density: .inf}\n"));
  EXPECT_EQ(e.key(), "robots.solo.encoders.noise_density");
  EXPECT_NE(std::string(e.what()).find("must be finite"), std::string::npos) << e.what();

  e = loadError(writeScenario("huge", "    body: {wheel_radius: 1e300}\n"));
  EXPECT_EQ(e.key(), "robots.solo.body.wheel_radius");
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
}

TEST(Ranges, PosesExtentsAndMapOriginsAreBounded) {
  ConfigError e = loadError(writeScenario("start", ""), {"robots.solo.start=[1e300, 0, 0]"});
  EXPECT_EQ(e.key(), "robots.solo.start");
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  e = loadError(writeScenario("theta", ""), {"robots.solo.start=[0, 0, 1e9]"});
  EXPECT_EQ(e.key(), "robots.solo.start");

  const std::string boxes = writeScenario("box", "", "world:\n  boxes:\n    - {size: [1, 1e30]}\n");
  e = loadError(boxes);
  EXPECT_EQ(e.key(), "world.boxes.size");
  EXPECT_EQ(e.line(), 3);
  e = loadError(
      writeScenario("box_nan", "", "world:\n  boxes:\n    - {size: [1, 1], angle: .nan}\n"));
  EXPECT_EQ(e.key(), "world.boxes.angle");
  e = loadError(
      writeScenario("wall", "", "world:\n  walls:\n    - {points: [[0, 0], [1e12, 0]]}\n"));
  EXPECT_EQ(e.key(), "world.walls.points");

  const std::string map = testing::TempDir() + "/huge_origin.yaml";
  std::ofstream(map) << "image: " << kSource << "/tests/data/maps/depot.pgm\nmode: trinary\n"
                     << "resolution: 0.05\norigin: [1e200, 0.0, 0]\nnegate: 0\n"
                     << "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
  e = loadError(writeScenario("map_origin", "", "world: {map: " + map + "}\n"));
  EXPECT_EQ(e.key(), "world.map");
  EXPECT_NE(std::string(e.what()).find("origin"), std::string::npos) << e.what();
}

TEST(Ranges, SetOverridesAreReportedAsSet) {
  const ConfigError e = loadError(writeScenario("set_range", ""), {"robots.solo.body.mass=1e9"});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.key(), "robots.solo.body.mass");
}

TEST(DidYouMean, ASectionKeyTypoIsNamed) {
  const ConfigError e = loadError(writeScenario("typo", "    body: {wheel_radus: 0.1}\n"));
  EXPECT_EQ(e.key(), "robots.solo.body.wheel_radus");
  EXPECT_NE(std::string(e.what()).find("did you mean 'wheel_radius'"), std::string::npos)
      << e.what();
}

TEST(BodyLimits, ControllerSpeedIsCheckedAgainstTheRobot) {
  // 0.5 m/s is fine for the default body (0.8 m/s) but not for one whose wheels allow 0.25.
  const std::string ok = writeScenario("fast_ok", "    body: {max_wheel_speed: 6.4}\n");
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = {"robots.solo.controller.speed=0.5"};
  EXPECT_NO_THROW(loadScenario(ok, o, registry));
  const ConfigError e = loadError(writeScenario("slow_body", "    body: {max_wheel_speed: 2}\n"),
                                  {"robots.solo.controller.speed=0.5"});
  EXPECT_EQ(e.key(), "robots.solo.controller.speed");
  EXPECT_NE(std::string(e.what()).find("must be in [0, 0.25]"), std::string::npos) << e.what();
}

TEST(CrossRules, FollowerBonusNamesTheKeyAndUsesTheRobotLimit) {
  DistanceFollowerParams p;
  p.follower.giovanni.speed = 0.7;
  const ParamSet at = DistanceFollowerParams::schema().params(p);
  ControllerContext ctx;
  ctx.limits.max_speed = 0.8;
  try {
    p.checkSpeeds(at, ctx);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "huge_bonus");
  }
  ctx.limits.max_speed = 1.0;
  EXPECT_NO_THROW(p.checkSpeeds(at, ctx));
  p.hysteresis.far_margin = 0.05;  // below leader_margin 0.1
  EXPECT_THROW(DistanceFollowerParams::schema().from(DistanceFollowerParams::schema().params(p)),
               ConfigError);
}

}  // namespace
}  // namespace formsim
