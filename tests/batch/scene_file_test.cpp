// io/scene_file: a scenario's compiled scene written as /scene and read back holds the values
// of the spec it came from, for every shipped scenario and for the parts they leave at their
// defaults (boxes, walls, per-link settings with outages, plugins).
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "core/config_error.hpp"
#include "io/h5.hpp"
#include "scenario/loader.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;

std::string sourceFile(const std::string& rel) { return std::string(FORMSIM_SOURCE_DIR) + rel; }

// Every value of `b` as `a` has it, and no more names: what a schema's fields or a
// controller's declared parameters must keep through the file.
void expectSameParams(const ParamSet& a, const ParamSet& b, const std::string& what) {
  ASSERT_EQ(a.values().size(), b.values().size()) << what;
  for (const auto& [name, v] : a.values()) {
    ASSERT_TRUE(b.has(name)) << what << "." << name;
    const ParamValue& w = b.value(name);
    EXPECT_EQ(v.type, w.type) << what << "." << name;
    EXPECT_EQ(v.number, w.number) << what << "." << name;
    EXPECT_EQ(v.flag, w.flag) << what << "." << name;
    EXPECT_EQ(v.text, w.text) << what << "." << name;
    EXPECT_EQ(v.vec, w.vec) << what << "." << name;
  }
}

template <class T>
void expectSame(const T& a, const T& b, const std::string& what) {
  expectSameParams(T::schema().params(a), T::schema().params(b), what);
}

void expectSameLink(const LinkParams& a, const LinkParams& b, const std::string& what) {
  expectSame(a, b, what);
  ASSERT_EQ(a.outages.size(), b.outages.size()) << what;
  for (std::size_t i = 0; i < a.outages.size(); ++i) {
    EXPECT_EQ(a.outages[i].begin, b.outages[i].begin) << what;
    EXPECT_EQ(a.outages[i].end, b.outages[i].end) << what;
  }
}

void expectSceneOf(const ScenarioSpec& spec, const Scene& s) {
  EXPECT_EQ(s.name, spec.name);
  EXPECT_EQ(s.seed, spec.seed);
  EXPECT_EQ(s.dt, spec.dt);
  EXPECT_EQ(s.max_ticks, spec.max_ticks);
  EXPECT_EQ(s.record_every, spec.record_every);
  EXPECT_EQ(s.record_events, spec.record_events);
  EXPECT_EQ(s.steady_after, spec.steady_after);
  EXPECT_EQ(s.plugins, spec.plugins);
  ASSERT_EQ(s.robots.size(), spec.robots.size());
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& a = spec.robots[i];
    const RobotSpec& b = s.robots[i];
    const std::string at = spec.name + "/" + a.name;
    EXPECT_EQ(a.name, b.name) << at;  // scenario order
    EXPECT_EQ(a.start.x, b.start.x) << at;
    EXPECT_EQ(a.start.y, b.start.y) << at;
    EXPECT_EQ(a.start.theta, b.start.theta) << at;
    expectSame(a.body, b.body, at + ".body");
    expectSame(a.encoders, b.encoders, at + ".encoders");
    EXPECT_EQ(a.localization, b.localization) << at;
    EXPECT_EQ(a.controller_type, b.controller_type) << at;
    expectSameParams(a.controller_params, b.controller_params, at + ".controller");
    EXPECT_EQ(a.control_every, b.control_every) << at;
    EXPECT_EQ(a.leader, b.leader) << at;
    EXPECT_EQ(a.record_scans, b.record_scans) << at;
    ASSERT_EQ(a.laser.has_value(), b.laser.has_value()) << at;
    if (a.laser) expectSame(*a.laser, *b.laser, at + ".laser");
    ASSERT_EQ(a.formation.has_value(), b.formation.has_value()) << at;
    if (a.formation) expectSame(*a.formation, *b.formation, at + ".formation");
    ASSERT_EQ(a.safety_filter.has_value(), b.safety_filter.has_value()) << at;
    if (a.safety_filter) expectSame(*a.safety_filter, *b.safety_filter, at + ".safety_filter");
    ASSERT_EQ(a.gate.has_value(), b.gate.has_value()) << at;  // the office scenarios have one
    if (a.gate) expectSame(*a.gate, *b.gate, at + ".localization");
    ASSERT_EQ(a.amcl.has_value(), b.amcl.has_value()) << at;
    if (a.amcl) {
      expectSame(a.amcl->params, b.amcl->params, at + ".amcl");
      EXPECT_EQ(a.amcl->initial_pose.x, b.amcl->initial_pose.x) << at;
      EXPECT_EQ(a.amcl->initial_pose.y, b.amcl->initial_pose.y) << at;
      EXPECT_EQ(a.amcl->initial_pose.theta, b.amcl->initial_pose.theta) << at;
      EXPECT_EQ(a.amcl->initial_cov, b.amcl->initial_cov) << at;
      EXPECT_EQ(a.amcl->global_localization, b.amcl->global_localization) << at;
      EXPECT_EQ(a.amcl->record_particles_every, b.amcl->record_particles_every) << at;
    }
  }
  const WorldSpec& w = spec.world;
  ASSERT_EQ(w.boxes.size(), s.world.boxes.size());
  for (std::size_t i = 0; i < w.boxes.size(); ++i) {
    EXPECT_EQ(w.boxes[i].center, s.world.boxes[i].center);
    EXPECT_EQ(w.boxes[i].size, s.world.boxes[i].size);
    EXPECT_EQ(w.boxes[i].angle, s.world.boxes[i].angle);
  }
  ASSERT_EQ(w.walls.size(), s.world.walls.size());
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    EXPECT_EQ(w.walls[i].closed, s.world.walls[i].closed);
    EXPECT_EQ(w.walls[i].points, s.world.walls[i].points);
  }
  EXPECT_EQ(w.robot_collisions, s.world.robot_collisions);
  EXPECT_EQ(w.step_every_body, s.world.step_every_body);
  EXPECT_EQ(w.map_file, s.world.map_file);
  ASSERT_EQ(w.map != nullptr, s.world.map != nullptr);
  if (w.map) {
    EXPECT_EQ(w.map->width, s.world.map->width);
    EXPECT_EQ(w.map->height, s.world.map->height);
    EXPECT_EQ(w.map->resolution, s.world.map->resolution);
    EXPECT_EQ(w.map->origin.x, s.world.map->origin.x);
    EXPECT_EQ(w.map->origin.y, s.world.map->origin.y);
    EXPECT_EQ(w.map->origin.theta, s.world.map->origin.theta);
    EXPECT_TRUE(w.map->cells == s.world.map->cells);
  }
  expectSameLink(spec.network, s.network, "network");
  ASSERT_EQ(spec.links.size(), s.links.size());
  for (std::size_t i = 0; i < spec.links.size(); ++i) {
    EXPECT_EQ(spec.links[i].from, s.links[i].from);
    EXPECT_EQ(spec.links[i].to, s.links[i].to);
    expectSameLink(spec.links[i].params, s.links[i].params, "link");
  }
}

Scene roundTrip(const ScenarioSpec& spec, const std::string& name) {
  const std::string path = testing::TempDir() + "/formsim_scene_" + name + ".h5";
  {
    const h5::Handle f = h5::createFile(path);
    writeScene(f, sceneOf(spec));
  }
  const h5::Handle f = h5::openFile(path, false);
  std::optional<Scene> s = readScene(f, path);
  if (!s) throw std::runtime_error("no /scene in " + path);
  return *s;
}

TEST(SceneFile, EveryShippedScenarioRoundTrips) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(sourceFile("/scenarios")))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    ControllerRegistry registry = builtinControllers();
    const ScenarioSpec spec = loadScenario(file.string(), LoadOptions{}, registry);
    expectSceneOf(spec, roundTrip(spec, file.stem().string()));
  }
}

// What no shipped scenario sets: boxes, walls, per-link settings, outages, plugins, a global
// AMCL start, another control rate, a scenario formation, a safety filter.
TEST(SceneFile, TheRarerPartsRoundTrip) {
  ControllerRegistry registry = builtinControllers();
  ScenarioSpec spec =
      loadScenario(sourceFile("/scenarios/eight_offset_amcl.yaml"), LoadOptions{}, registry);
  spec.world.boxes.push_back({Vec2(1.5, -2.0), Vec2(0.3, 0.7), 0.25});
  spec.world.walls.push_back({{Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}, true});
  spec.world.walls.push_back({{Vec2(-1, -1), Vec2(-1, 5)}, false});
  spec.world.robot_collisions = false;
  spec.network.loss = 0.125;
  spec.network.outages = {{100, 250}, {400, 401}};
  LinkParams link;
  link.latency = 7;
  link.jitter = 2;
  link.outages = {{10, 20}};
  spec.links.push_back({"leader", "follower", link});
  spec.plugins = {"/opt/lib/libmy_controller.so"};
  spec.robots[1].control_every = 3;
  spec.robots[1].amcl->global_localization = true;
  spec.robots[1].amcl->initial_cov(0, 1) = 0.01;
  spec.robots[1].amcl->record_particles_every = 4;
  spec.robots[0].record_scans = true;
  spec.record_events = true;
  spec.steady_after = 12.5;
  FormationSpec formation;
  formation.kind = "along_track";
  formation.along_track = 1.75;
  formation.band = 0.3;
  spec.robots[1].formation = formation;
  BarrierFilterParams filter;
  filter.safe_distance = 1.25;
  spec.robots[0].safety_filter = filter;
  expectSceneOf(spec, roundTrip(spec, "rare"));
}

TEST(SceneFile, NoSceneIsNotAnError) {
  const std::string path = testing::TempDir() + "/formsim_scene_none.h5";
  { const h5::Handle f = h5::createFile(path); }
  EXPECT_FALSE(readScene(h5::openFile(path, false), path).has_value());
}

TEST(SceneFile, VersionsNewerThanThisBuild) {
  EXPECT_TRUE(newerThanThisBuild("99.0.0"));
  EXPECT_TRUE(newerThanThisBuild("0.1.1"));
  EXPECT_TRUE(newerThanThisBuild("0.10.0"));  // numbers, not text
  EXPECT_FALSE(newerThanThisBuild("0.1.0"));
  EXPECT_FALSE(newerThanThisBuild("0.0.9"));
  EXPECT_FALSE(newerThanThisBuild("unknown"));
  EXPECT_FALSE(newerThanThisBuild(""));
}

}  // namespace
}  // namespace formsim
