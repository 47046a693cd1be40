#include "scenario/sections.hpp"

#include <filesystem>
#include <stdexcept>

#include "config/yaml_reader.hpp"
#include "path/generators.hpp"

namespace formsim {

namespace fs = std::filesystem;

const Schema<PhysicsSection>& PhysicsSection::schema() {
  using P = PhysicsSection;
  static const Schema<P> s =
      Schema<P>()
          .number("rate", &P::rate, "Hz", Range::closed(1.0, 100000.0),
                  "physics rate; one tick is 1/rate s")
          .boolean("robot_collisions", &P::robot_collisions,
                   "false: robots pass through each other (overlaps still count as collisions)")
          .boolean("step_every_body", &P::step_every_body,
                   "true: Box2D steps every robot every tick; false: robots that cannot touch "
                   "anything this tick move as Box2D would move them, without Box2D (faster)")
          .integer("velocity_iterations", &P::velocity_iterations, Range::closed(1, 1000),
                   "Box2D's velocity iterations a step (b2World::Step); fewer: cheaper "
                   "contacts, softer pushes (ARGoS's dynamics2d iterations)")
          .integer("position_iterations", &P::position_iterations, Range::closed(1, 1000),
                   "Box2D's position iterations a step (b2World::Step); fewer: cheaper "
                   "contacts, deeper overlaps")
          .boolean("continuous", &P::continuous,
                   "false: no time of impact (Box2D's continuous collision, robots as bullets); "
                   "cheaper contacts, fast robots could pass through thin walls");
  return s;
}

const Schema<RecordSection>& RecordSection::schema() {
  static const Schema<RecordSection> s = Schema<RecordSection>().integer(
      "every", &RecordSection::every, Range::closed(1, 1000000), "ticks between recorded samples");
  return s;
}

const Schema<MetricsSection>& MetricsSection::schema() {
  static const Schema<MetricsSection> s = Schema<MetricsSection>().number(
      "steady_after", &MetricsSection::steady_after, "s", Range::closed(-1.0, 1e7),
      "time after which formation errors count as steady; -1: from the first entry into the band");
  return s;
}

const Schema<WorldMapSection>& WorldMapSection::schema() {
  static const Schema<WorldMapSection> s = Schema<WorldMapSection>().choice(
      "map", &WorldMapSection::map, {}, "ROS map YAML (relative to the scenario); none: geometry");
  return s;
}

const Schema<WorldSpec::Box>& boxSchema() {
  using B = WorldSpec::Box;
  static const Schema<B> s =
      Schema<B>()
          .vec2("center", &B::center, "m", kWorldCoordinate, "centre [x, y]")
          .vec2("size", &B::size, "m", Range::above(0.0, 2e4), "side lengths [w, h]")
          .required()
          .number("angle", &B::angle, "rad", kAngleRange, "rotation about the centre");
  return s;
}

const Schema<WorldSpec::Wall>& wallSchema() {
  using W = WorldSpec::Wall;
  static const Schema<W> s =
      Schema<W>()
          .points("points", &W::points, 2, "m", kWorldCoordinate, "polyline [[x, y], ...]")
          .required()
          .boolean("closed", &W::closed, "close the polyline into a polygon outline");
  return s;
}

std::string resolveRelative(const std::string& scenario_file, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

namespace {

template <class T, Path (*Make)(const T&)>
PathKindInfo generator(std::string type, std::string description) {
  return {std::move(type), std::move(description), T::schema().specs(),
          [](const ParamSet& p, const std::string&) { return Make(T::schema().from(p)); }};
}

Path pathFromCsv(const ParamSet& p, const std::string& scenario_file) {
  const std::string file = CsvPathParams::schema().from(p).file;
  if (file.empty()) throw p.error("file", "missing required CSV file name");
  const std::string resolved = resolveRelative(scenario_file, file);
  if (const std::string problem = inputFileProblem(resolved); !problem.empty())
    throw p.error("file",
                  problem == "not found"
                      ? "path file not found: " + resolved
                      : std::string("path file ").append(resolved).append(" ").append(problem));
  return loadPathCsv(resolved);
}

}  // namespace

std::vector<PathKindInfo> pathKinds() {
  return {
      generator<EightParams, makeEight>("eight", "the thesis's figure eight (Figure 3.1)"),
      generator<LineParams, makeLine>("line", "a straight line"),
      generator<CircleParams, makeCircle>("circle", "a circle, laps times"),
      generator<RectangleParams, makeRectangle>("rectangle", "a rectangle, counter-clockwise"),
      generator<LemniscateParams, makeLemniscate>("lemniscate",
                                                  "a lemniscate of Bernoulli (a figure eight)"),
      {"points", "inline points", PointsParams::schema().specs(),
       [](const ParamSet& p, const std::string&) {
         return Path(PointsParams::schema().from(p).points);
       }},
      {"csv", "x,y rows from a CSV file", CsvPathParams::schema().specs(), pathFromCsv},
  };
}

}  // namespace formsim

namespace formsim {

namespace {

SectionInfo section(std::string name, std::string key, std::string description,
                    std::vector<ParamSpec> params) {
  return {std::move(name), std::move(key), std::move(description), std::move(params)};
}

std::vector<SectionInfo> pathSections() {
  std::vector<SectionInfo> out;
  for (const PathKindInfo& k : pathKinds())
    out.push_back(section("paths." + k.type, "robots.<name>.path (type: " + k.type + ")",
                          k.description, k.params));
  out.push_back(section("paths.resampling", "robots.<name>.path", "any path type",
                        PathResampling::schema().specs()));
  return out;
}

std::vector<SectionInfo> worldSections() {
  return {
      section("world", "world", "the world's map", WorldMapSection::schema().specs()),
      section("world.boxes", "world.boxes[]", "a list of boxes", boxSchema().specs()),
      section("world.walls", "world.walls[]", "a list of wall polylines", wallSchema().specs())};
}

}  // namespace

std::vector<std::string> listSections() {
  return {"controllers", "laser", "amcl",    "body",   "encoders", "paths",
          "network",     "world", "physics", "record", "metrics"};
}

std::vector<SectionInfo> sectionInfo(const std::string& what, const ControllerRegistry& registry) {
  if (what == "controllers") {
    std::vector<SectionInfo> out;
    for (const ControllerInfo& c : registry.entries())
      out.push_back(section(c.type, "robots.<name>.controller", c.description, c.params));
    return out;
  }
  if (what == "laser")
    return {section("laser", "robots.<name>.laser", "2-D laser scanner",
                    LaserParams::schema().specs())};
  if (what == "amcl")
    return {section("amcl", "robots.<name>.amcl", "nav2_amcl's parameters, nav2 names",
                    AmclParams::schema().specs())};
  if (what == "body")
    return {section("body", "robots.<name>.body", "Volksbot drive and footprint",
                    VolksbotParams::schema().specs())};
  if (what == "encoders")
    return {section("encoders", "robots.<name>.encoders", "wheel encoders",
                    EncoderParams::schema().specs())};
  if (what == "paths") return pathSections();
  if (what == "network")
    return {section("network", "network, links[]", "every leader -> follower link",
                    LinkParams::schema().specs())};
  if (what == "world") return worldSections();
  if (what == "physics")
    return {section("physics", "physics", "the physics step", PhysicsSection::schema().specs())};
  if (what == "record")
    return {
        section("record", "record", "what the run file keeps", RecordSection::schema().specs())};
  if (what == "metrics")
    return {section("metrics", "metrics", "how metrics are computed",
                    MetricsSection::schema().specs())};
  throw std::invalid_argument("unknown section '" + what + "'");
}

}  // namespace formsim
