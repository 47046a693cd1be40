#include "scenario/loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "control/plugin.hpp"
#include "maps/ros_map.hpp"
#include "path/generators.hpp"
#include "scenario/yaml_reader.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

std::string resolvePath(const std::string& scenario_file, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

// The path of a robot: a generator with its own parameters, then optional resampling.
Path readPath(MapReader r, const std::string& scenario_file) {
  const std::string type =
      r.choice("type", "eight", {"eight", "line", "circle", "rectangle", "points", "csv"});
  Path path;
  try {
    if (type == "eight") {
      EightParams p;
      p.radius = r.number("radius", p.radius, 0.1, 100.0);
      p.big_curve_angle = r.number("big_curve_angle", p.big_curve_angle, 270.000001, 330.0);
      p.spacing_straight = r.number("spacing_straight", p.spacing_straight, 0.01, 100.0);
      p.spacing_curve = r.number("spacing_curve", p.spacing_curve, 0.01, 100.0);
      p.laps = static_cast<int>(r.integer("laps", p.laps, 1, 1000));
      path = makeEight(p);
    } else if (type == "line") {
      LineParams p;
      p.from = r.vec2("from", p.from);
      p.to = r.vec2("to", p.to);
      p.spacing = r.number("spacing", p.spacing, 0.01, 100.0);
      path = makeLine(p);
    } else if (type == "circle") {
      CircleParams p;
      p.center = r.vec2("center", p.center);
      p.radius = r.number("radius", p.radius, 0.1, 100.0);
      p.spacing = r.number("spacing", p.spacing, 0.01, 100.0);
      p.start_angle = r.number("start_angle", p.start_angle);
      p.clockwise = r.boolean("clockwise", p.clockwise);
      p.laps = static_cast<int>(r.integer("laps", p.laps, 1, 1000));
      path = makeCircle(p);
    } else if (type == "rectangle") {
      RectangleParams p;
      p.corner = r.vec2("corner", p.corner);
      p.width = r.number("width", p.width, 0.01, 1000.0);
      p.height = r.number("height", p.height, 0.01, 1000.0);
      p.spacing = r.number("spacing", p.spacing, 0.01, 100.0);
      p.laps = static_cast<int>(r.integer("laps", p.laps, 1, 1000));
      path = makeRectangle(p);
    } else if (type == "points") {
      path = Path(r.points("points", 2));
    } else {
      const std::string file = r.text("file", "");
      if (file.empty()) throw r.error("file", "missing required CSV file name");
      const std::string resolved = resolvePath(scenario_file, file);
      if (!fs::exists(resolved)) throw r.error("file", "path file not found: " + resolved);
      path = loadPathCsv(resolved);
    }
  } catch (const std::invalid_argument& e) {
    throw r.error("type", e.what());
  }
  const double max_segment = r.number("max_segment", 0.0, 0.0, 1000.0);
  if (max_segment > 0.0) path = path.resampled(max_segment);
  r.finish();
  return path;
}

VolksbotParams readBody(MapReader r) {
  VolksbotParams b;
  b.wheel_radius = r.number("wheel_radius", b.wheel_radius, 0.01, 1.0);
  b.wheel_separation = r.number("wheel_separation", b.wheel_separation, 0.05, 5.0);
  b.max_wheel_speed = r.number("max_wheel_speed", b.max_wheel_speed, 0.01, 100.0);
  b.max_wheel_accel = r.number("max_wheel_accel", b.max_wheel_accel, 0.01, 1000.0);
  b.length = r.number("length", b.length, 0.01, 10.0);
  b.width = r.number("width", b.width, 0.01, 10.0);
  b.mass = r.number("mass", b.mass, 0.1, 1000.0);
  b.e_d = r.number("e_d", b.e_d, 0.5, 2.0);
  b.e_b = r.number("e_b", b.e_b, 0.5, 2.0);
  r.finish();
  return b;
}

EncoderParams readEncoders(MapReader r) {
  EncoderParams e;
  e.ticks_per_rev = r.number("ticks_per_rev", e.ticks_per_rev, 1.0, 1e9);
  e.noise = r.number("noise", e.noise, 0.0, 1.0);
  e.slip_probability = r.number("slip_probability", e.slip_probability, 0.0, 1.0);
  e.slip_fraction = r.number("slip_fraction", e.slip_fraction, 0.0, 1.0);
  r.finish();
  return e;
}

LinkParams readLink(MapReader& r, double dt, const LinkParams& def) {
  LinkParams l = def;
  l.latency =
      static_cast<std::uint64_t>(r.integer("latency", static_cast<long>(def.latency), 0, 1000000));
  l.jitter =
      static_cast<std::uint64_t>(r.integer("jitter", static_cast<long>(def.jitter), 0, 1000000));
  l.loss = r.number("loss", def.loss, 0.0, 1.0);
  if (r.has("outages")) {
    l.outages.clear();
    for (const YAML::Node& o : r.sequence("outages")) {
      if (!o.IsSequence() || o.size() != 2)
        throw r.source().error(r.keyOf("outages"), o, "expected [begin, end] in seconds");
      const double b = o[0].as<double>(), e = o[1].as<double>();
      if (!(b >= 0.0 && e > b))
        throw r.source().error(r.keyOf("outages"), o, "an outage needs 0 <= begin < end");
      l.outages.push_back({static_cast<std::uint64_t>(std::llround(b / dt)),
                           static_cast<std::uint64_t>(std::llround(e / dt))});
    }
  } else {
    r.consume("outages");
  }
  return l;
}

void checkFormationGraph(const ScenarioSpec& spec, MapReader& robots) {
  for (const RobotSpec& r : spec.robots) {
    if (r.leader.empty()) continue;
    if (r.leader == r.name)
      throw robots.map(r.name).error("leader", "a robot cannot follow itself");
    if (spec.robotIndex(r.leader) < 0) {
      std::vector<std::string> names;
      for (const RobotSpec& o : spec.robots) names.push_back(o.name);
      const std::string hint = didYouMean(r.leader, names);
      throw robots.map(r.name).error("leader",
                                     "unknown leader '" + r.leader + "'" +
                                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  }
  // Acyclic: walking up the leaders from any robot must end within N steps.
  for (const RobotSpec& r : spec.robots) {
    std::string at = r.name;
    for (std::size_t steps = 0; !at.empty(); ++steps) {
      if (steps > spec.robots.size())
        throw robots.map(r.name).error("leader",
                                       "the formation graph has a cycle through '" + r.name + "'");
      at = spec.robots[static_cast<std::size_t>(spec.robotIndex(at))].leader;
    }
  }
}

}  // namespace

void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                    std::set<std::string>& overridden) {
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set", 0, o, "expected dotted.key=value");
    const std::string key = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set", 0, key, std::string("cannot parse value: ") + e.msg);
    }
    const std::vector<std::string> parts = split(key, '.');
    // Walk down, creating maps where needed; the last part receives the value.
    std::function<void(YAML::Node, std::size_t)> set = [&](YAML::Node node, std::size_t i) {
      const std::string& p = parts[i];
      if (p.empty()) throw ConfigError("--set", 0, key, "empty key component");
      if (i + 1 == parts.size()) {
        node[p] = value;
        return;
      }
      YAML::Node next = node[p];
      if (!next.IsDefined() || next.IsNull()) {
        node[p] = YAML::Node(YAML::NodeType::Map);
        next = node[p];
      } else if (!next.IsMap()) {
        throw ConfigError("--set", 0, key,
                          "'" + p + "' is not a map, so it has no key '" + parts[i + 1] + "'");
      }
      set(next, i + 1);
    };
    set(root, 0);
    overridden.insert(key);
  }
}

ScenarioSpec loadScenario(const std::string& file, const LoadOptions& options,
                          ControllerRegistry& registry) {
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  YAML::Node root = loadYamlMap(file, "scenario");
  applyOverrides(root, options.overrides, source->overridden);

  YAML::Node resolved(YAML::NodeType::Map);
  MapReader top(source, root, "", resolved);
  ScenarioSpec spec;
  spec.source_file = file;
  spec.name = top.text("name", fs::path(file).stem().string());
  if (options.seed) {
    top.consume("seed");
    resolved["seed"] = *options.seed;
    spec.seed = *options.seed;
  } else {
    spec.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, 9007199254740991L));
  }

  MapReader physics = top.map("physics");
  const double rate = physics.number("rate", 100.0, 1.0, 100000.0);
  spec.dt = 1.0 / rate;
  spec.world.robot_collisions = physics.boolean("robot_collisions", true);
  physics.finish();
  const double duration = top.number("duration", 120.0, 0.0, 1e7);
  spec.max_ticks = static_cast<std::uint64_t>(std::llround(duration * rate));
  MapReader metrics = top.map("metrics");
  spec.steady_after = metrics.number("steady_after", -1.0, -1.0, 1e7);
  metrics.finish();
  MapReader record = top.map("record");
  spec.record_every = static_cast<int>(record.integer("every", 1, 1, 1000000));
  record.finish();

  // Plugins first: they add controller types the robots may use.
  for (const YAML::Node& p : top.sequence("plugins")) {
    if (!p.IsScalar()) throw source->error("plugins", p, "expected a library path");
    spec.plugins.push_back(resolvePath(file, p.Scalar()));
    if (!fs::exists(spec.plugins.back()))
      throw source->error("plugins", p, "plugin not found: " + spec.plugins.back());
    try {
      loadControllerPlugin(spec.plugins.back(), registry);
    } catch (const std::runtime_error& e) {
      throw source->error("plugins", p, e.what());
    }
  }

  MapReader world = top.map("world");
  for (const YAML::Node& b : world.sequence("boxes")) {
    MapReader br(source, b, world.keyOf("boxes"), YAML::Node(YAML::NodeType::Map));
    WorldSpec::Box box;
    box.center = br.vec2("center", box.center);
    const std::vector<double> size = br.numbers("size", 2);
    if (size[0] <= 0.0 || size[1] <= 0.0) throw br.error("size", "sides must be > 0");
    box.size = {size[0], size[1]};
    box.angle = br.number("angle", 0.0);
    br.finish();
    spec.world.boxes.push_back(box);
  }
  for (const YAML::Node& w : world.sequence("walls")) {
    MapReader wr(source, w, world.keyOf("walls"), YAML::Node(YAML::NodeType::Map));
    WorldSpec::Wall wall;
    wall.points = wr.points("points", 2);
    wall.closed = wr.boolean("closed", false);
    wr.finish();
    spec.world.walls.push_back(wall);
  }
  if (world.has("map")) {
    const std::string map_file = resolvePath(file, world.text("map", ""));
    if (!fs::exists(map_file)) throw world.error("map", "map file not found: " + map_file);
    try {
      spec.world.map = std::make_shared<const OccupancyMap>(loadRosMap(map_file));
    } catch (const ConfigError& e) {
      throw world.error("map", std::string("bad map: ") + e.what());
    }
    spec.world.map_file = map_file;
  } else {
    world.consume("map");
  }
  world.finish();

  MapReader net = top.map("network");
  spec.network = readLink(net, spec.dt, LinkParams{});
  net.finish();

  MapReader robots = top.map("robots");
  const std::vector<std::string> names = top.keysOf("robots");
  if (names.empty()) throw top.error("robots", "a scenario needs at least one robot");
  for (const std::string& name : names) {
    MapReader r = robots.map(name);
    RobotSpec rs;
    rs.name = name;
    rs.start = r.pose("start");
    rs.body = readBody(r.map("body"));
    rs.encoders = readEncoders(r.map("encoders"));
    const std::string loc = r.choice("localization", "odometry", {"truth", "odometry", "amcl"});
    rs.localization = loc == "truth"      ? LocalizationKind::kTruth
                      : loc == "odometry" ? LocalizationKind::kOdometry
                                          : LocalizationKind::kAmcl;
    if (r.has("laser")) {
      MapReader lr = r.map("laser");
      rs.record_scans = lr.boolean("record", false);
      rs.laser = readLaserParams(lr.params(laserParamSpecs(), {}));
      lr.finish();
    } else {
      r.consume("laser");
    }
    if (rs.localization == LocalizationKind::kAmcl) {
      if (!rs.laser)
        throw r.error("localization", "amcl needs a laser: add robots." + name + ".laser");
      MapReader ar = r.map("amcl");
      AmclSpec a;
      // nav2_amcl's ROS plumbing keys are accepted so a nav2 parameter block pastes unchanged;
      // they mean nothing in a simulation without ROS.
      const std::set<std::string> ros_only = {"base_frame_id",
                                              "global_frame_id",
                                              "odom_frame_id",
                                              "scan_topic",
                                              "map_topic",
                                              "tf_broadcast",
                                              "transform_tolerance",
                                              "save_pose_rate",
                                              "use_sim_time",
                                              "set_initial_pose",
                                              "always_reset_initial_pose",
                                              "first_map_only_",
                                              "bond_heartbeat_period",
                                              "introspection_mode"};
      a.params = readAmclParams(ar.params(amclParamSpecs(), ros_only));
      if (!ar.has("initial_pose")) {
        ar.consume("initial_pose");
        a.initial_pose = rs.start;
      } else if (ar.node()["initial_pose"].IsMap()) {
        MapReader ip = ar.map("initial_pose");  // nav2's form: {x, y, z, yaw}
        a.initial_pose = {ip.number("x", rs.start.x), ip.number("y", rs.start.y),
                          ip.number("yaw", rs.start.theta)};
        ip.number("z", 0.0);
        ip.finish();
      } else {
        a.initial_pose = ar.pose("initial_pose");
      }
      // nav2_amcl's defaults: 0.5 m and pi/12 rad standard deviations.
      const std::vector<double> cov = ar.has("initial_cov")
                                          ? ar.numbers("initial_cov", 3)
                                          : std::vector<double>{0.25, 0.25, 0.0685};
      if (!ar.has("initial_cov")) ar.consume("initial_cov");
      for (double c : cov)
        if (c < 0.0) throw ar.error("initial_cov", "variances must be >= 0");
      a.initial_cov = Eigen::Vector3d(cov[0], cov[1], cov[2]).asDiagonal();
      a.global_localization = ar.boolean("global_localization", false);
      ar.finish();
      rs.amcl = a;
    } else if (r.has("amcl")) {
      throw r.error("amcl", "amcl parameters need localization: amcl");
    } else {
      r.consume("amcl");
    }
    rs.leader = r.text("leader", "");
    if (r.has("path")) {
      rs.path = readPath(r.map("path"), file);
    } else {
      r.consume("path");
    }
    MapReader c = r.map("controller");
    const std::string type = c.text("type", "");
    if (type.empty())
      throw c.error("type", "missing controller type; valid types: " + registry.typeList());
    const ControllerInfo* info = registry.find(type);
    if (info == nullptr) {
      std::vector<std::string> types;
      for (const ControllerInfo& e : registry.entries()) types.push_back(e.type);
      const std::string hint = didYouMean(type, types);
      throw c.error("type", "unknown controller type '" + type + "'" +
                                (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                "; valid types: " + registry.typeList());
    }
    rs.controller_type = type;
    rs.control_every = static_cast<int>(c.integer("every", 1, 1, 1000000));
    rs.controller_params = c.params(info->params, {});
    c.finish();
    if (info->needs_path && !rs.path)
      throw r.error("path", "controller '" + type + "' needs a path");
    if (info->needs_leader && rs.leader.empty())
      throw r.error("leader", "controller '" + type + "' needs a leader");
    r.finish();
    spec.robots.push_back(std::move(rs));
  }
  robots.finish();
  checkFormationGraph(spec, robots);
  const bool any_laser = std::any_of(spec.robots.begin(), spec.robots.end(),
                                     [](const RobotSpec& r) { return r.laser.has_value(); });
  spec.built_world = buildWorld(spec.world, any_laser);
  for (const YAML::Node& l : top.sequence("links")) {
    MapReader lr(source, l, "links", YAML::Node(YAML::NodeType::Map));
    ScenarioSpec::LinkOverride o;
    o.from = lr.text("from", "");
    o.to = lr.text("to", "");
    const int to = spec.robotIndex(o.to);
    if (to < 0 || spec.robots[static_cast<std::size_t>(to)].leader != o.from)
      throw lr.error("to", "no formation link " + o.from + " -> " + o.to);
    o.params = readLink(lr, spec.dt, spec.network);
    lr.finish();
    spec.links.push_back(o);
  }
  top.finish();

  // A dry run of every controller's configure() catches bad parameter combinations now.
  for (const RobotSpec& rs : spec.robots) {
    auto ctl = registry.find(rs.controller_type)->create();
    ControllerContext ctx{rs.name, rs.leader, spec.dt * rs.control_every,
                          rs.path ? &*rs.path : nullptr};
    ctl->configure(rs.controller_params, ctx);
  }

  YAML::Emitter emitter;
  emitter << resolved;
  spec.resolved_yaml = emitter.c_str();
  return spec;
}

}  // namespace formsim
