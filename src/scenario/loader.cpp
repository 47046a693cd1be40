#include "scenario/loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <unordered_map>

#include "config/yaml_reader.hpp"
#include "config/yaml_writer.hpp"
#include "control/plugin.hpp"
#include "maps/ros_map.hpp"
#include "path/generators.hpp"
#include "scenario/formation_check.hpp"
#include "scenario/sections.hpp"
#include "scenario/start_check.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

// Messages built with a stream: GCC 12's -Wrestrict misfires on chained std::string operator+.
template <typename... T>
std::string cat(const T&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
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

// A struct read strictly through its schema: every key checked, defaults from the struct (or
// from `base`), cross-field rules by T::validate naming the key. The caller calls finish().
template <class T>
T readFields(MapReader& r, const Schema<T>& schema, const T& base = T{},
             const std::set<std::string>& reserved = {}) {
  return schema.from(r.params(schema.specs(base), reserved));
}

template <class T>
T readSection(MapReader r, const std::set<std::string>& reserved = {}) {
  const T t = readFields(r, T::schema(), T{}, reserved);
  r.finish();
  return t;
}

// The encoders, refusing the per-tick keys issue 10 replaced by per-distance ones.
EncoderParams readEncoders(MapReader r) {
  for (const EncoderParams::Retired& old : EncoderParams::kRetired)
    if (r.has(old.key))
      throw r.error(old.key, std::string("'") + old.key +
                                 "' (per tick) was replaced by per-distance keys; use " + old.use);
  return readSection<EncoderParams>(r);
}

// The path of a robot: a generator with its own parameters, then optional resampling.
Path readPath(MapReader r, const std::string& scenario_file) {
  const std::vector<PathKindInfo> kinds = pathKinds();
  std::vector<std::string> types;
  for (const PathKindInfo& k : kinds) types.push_back(k.type);
  const std::string type = r.choice("type", types.front(), types);
  const PathKindInfo& kind = *std::find_if(kinds.begin(), kinds.end(),
                                           [&](const PathKindInfo& k) { return k.type == type; });
  Path path;
  try {
    path = kind.make(r.params(kind.params, {}), scenario_file);
  } catch (const std::invalid_argument& e) {
    throw r.error("type", e.what());
  }
  const PathResampling resampling = readFields(r, PathResampling::schema());
  // Generated and CSV paths too must stay within the world's coordinates (core/schema.hpp).
  for (const Vec2& p : path.points())
    if (!(std::abs(p.x()) <= kWorldCoordinate.max && std::abs(p.y()) <= kWorldCoordinate.max))
      throw r.error(type == "csv" ? "file" : "type",
                    cat("the path reaches (", formatNumber(p.x()), ", ", formatNumber(p.y()),
                        ") m, beyond the world's coordinates [", formatNumber(kWorldCoordinate.min),
                        ", ", formatNumber(kWorldCoordinate.max), "] m"));
  if (resampling.max_segment > 0.0) {
    // Resampling allocates length / max_segment points: bounded before it runs.
    if (path.length() / resampling.max_segment > 1e7)
      throw r.error("max_segment", cat("resampling would make more than 1e7 points (path length ",
                                       formatNumber(path.length()), " m)"));
    path = path.resampled(resampling.max_segment);
  }
  r.finish();
  return path;
}

// `outages: [[begin_s, end_s], ...]` in seconds, as ticks.
std::vector<Outage> readOutages(MapReader& r, double dt) {
  std::vector<Outage> outages;
  const std::string key = r.keyOf("outages");
  for (const YAML::Node& o : r.sequence("outages")) {
    if (!o.IsSequence() || o.size() != 2)
      throw r.source().error(key, o, "expected [begin, end] in seconds");
    double b = 0.0, e = 0.0;
    try {
      b = o[0].as<double>();
      e = o[1].as<double>();
    } catch (const YAML::Exception&) {
      throw r.source().error(key, o, "expected [begin, end] in seconds");
    }
    if (!(b >= 0.0 && e > b)) throw r.source().error(key, o, "an outage needs 0 <= begin < end");
    if (!(e <= 1e7)) throw r.source().error(key, o, "an outage must end within 1e7 s");
    outages.push_back({static_cast<std::uint64_t>(std::llround(b / dt)),
                       static_cast<std::uint64_t>(std::llround(e / dt))});
  }
  return outages;
}

LinkParams readLink(MapReader& r, double dt, const LinkParams& def) {
  LinkParams l = readFields(r, LinkParams::schema(), def);
  l.outages = def.outages;
  if (r.has("outages")) {
    l.outages = readOutages(r, dt);
  } else {
    r.consume("outages");
  }
  return l;
}

// A name read as `key` (a leader, a link's end) that refers to a robot: bad names are refused
// as such, not as "unknown robot", so the rule reads the same wherever a name is written.
void checkRobotReference(MapReader& r, const std::string& key, const std::string& name) {
  if (const std::string problem = robotNameProblem(name); !problem.empty())
    throw r.error(key, problem);
}

// Robot name -> index, built once: lookups by name would make validation O(N^2).
std::unordered_map<std::string, std::size_t> robotIndices(const ScenarioSpec& spec) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) index.emplace(spec.robots[i].name, i);
  return index;
}

void checkFormationGraph(const ScenarioSpec& spec, MapReader& robots) {
  const auto index = robotIndices(spec);
  std::vector<std::size_t> leader(spec.robots.size(), spec.robots.size());  // size(): none
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& r = spec.robots[i];
    if (r.leader.empty()) continue;
    if (r.leader == r.name)
      throw robots.map(r.name).error("leader", "a robot cannot follow itself");
    const auto it = index.find(r.leader);
    if (it == index.end()) {
      std::vector<std::string> names;
      for (const RobotSpec& o : spec.robots) names.push_back(o.name);
      const std::string hint = didYouMean(r.leader, names);
      throw robots.map(r.name).error("leader",
                                     "unknown leader '" + r.leader + "'" +
                                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    leader[i] = it->second;
  }
  // Acyclic: walking up the leaders from any robot must end. Each robot is walked once (state
  // 1 while on the current walk, 2 when known to reach a root), so this is O(N).
  std::vector<int> state(spec.robots.size(), 0);
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    std::size_t at = i;
    while (at < spec.robots.size() && state[at] == 0) {
      state[at] = 1;
      at = leader[at];
    }
    if (at < spec.robots.size() && state[at] == 1)
      throw robots.map(spec.robots[at].name)
          .error("leader",
                 "the formation graph has a cycle through '" + spec.robots[at].name + "'");
    for (at = i; at < spec.robots.size() && state[at] == 1; at = leader[at]) state[at] = 2;
  }
}

// A dry run of every controller's configure() catches bad parameter combinations now; what
// the configured controllers say (whom they hear, which place they hold) is checked across
// robots.
void checkControllers(const ScenarioSpec& spec, MapReader& robots,
                      const ControllerRegistry& registry) {
  std::vector<std::vector<std::string>> listens(spec.robots.size());
  std::vector<std::optional<FormationGoal>> goals(spec.robots.size());
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    const RobotSpec& rs = spec.robots[i];
    const std::unique_ptr<Controller> c = registry.find(rs.controller_type)->create();
    c->configure(rs.controller_params, controllerContext(spec, rs));
    listens[i] = c->listensTo();
    goals[i] = rs.formation ? std::optional(rs.formation->goal()) : c->formationGoal();
  }
  std::optional<FormationProblem> problem = communicationProblem(spec.robots, listens);
  if (!problem && spec.world.robot_collisions) problem = overlappingPlaces(spec.robots, goals);
  if (!problem) return;
  const RobotSpec& r = spec.robots[problem->robot];
  if (problem->section == "controller")
    throw r.controller_params.error(problem->key, problem->message);
  throw robots.map(r.name).map(problem->section).error(problem->key, problem->message);
}

}  // namespace

void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                    std::set<std::string>& overridden, std::map<std::string, int>* file_lines) {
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
    yaml::checkDuplicateKeys(value, "--set", key);
    const std::vector<std::string> parts = split(key, '.');
    // Walk down, creating maps where needed; the last part receives the value.
    std::function<void(YAML::Node, std::size_t)> set = [&](YAML::Node node, std::size_t i) {
      const std::string& p = parts[i];
      if (p.empty()) throw ConfigError("--set", 0, key, "empty key component");
      if (i + 1 == parts.size()) {
        const YAML::Node old = node[p];
        if (file_lines && old.IsDefined() && !overridden.count(key) && yaml::lineOf(old) > 0)
          file_lines->emplace(key, yaml::lineOf(old));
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

namespace {

// An opt-in switch that is mirrored into the resolved scenario only when given: a scenario
// without it resolves, and so hashes (experiment hashes, resume checks), as before it existed.
bool optionalFlag(MapReader& r, const std::string& name) {
  if (r.has(name)) return r.boolean(name, false);
  r.consume(name);
  return false;
}

// name, seed, physics, duration, metrics, record: the run's clock and what is recorded.
void readRunSettings(MapReader& top, const LoadOptions& options, ResolvedMap& resolved,
                     ScenarioSpec& spec) {
  spec.name = top.text("name", fs::path(spec.source_file).stem().string());
  if (options.seed) {
    top.consume("seed");
    resolved.putScalar("seed", std::to_string(*options.seed), true);
    spec.seed = *options.seed;
  } else {
    spec.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, 9007199254740991L));
  }
  const PhysicsSection physics = readSection<PhysicsSection>(top.map("physics"));
  spec.dt = 1.0 / physics.rate;
  spec.world.robot_collisions = physics.robot_collisions;
  spec.world.step_every_body = physics.step_every_body;
  spec.world.solver = {physics.velocity_iterations, physics.position_iterations,
                       physics.continuous};
  const double duration = top.number("duration", 120.0, 0.0, 1e7);
  spec.max_ticks = static_cast<std::uint64_t>(std::llround(duration * physics.rate));
  spec.steady_after = readSection<MetricsSection>(top.map("metrics")).steady_after;
  MapReader record = top.map("record");
  spec.record_every = readFields(record, RecordSection::schema()).every;
  spec.record_events = optionalFlag(record, "events");
  record.finish();
}

// Plugins first: they add controller types the robots may use.
void loadPlugins(MapReader& top, ScenarioSpec& spec, ControllerRegistry& registry) {
  const YamlSource& source = top.source();
  for (const YAML::Node& p : top.sequence("plugins")) {
    if (!p.IsScalar()) throw source.error("plugins", p, "expected a library path");
    spec.plugins.push_back(resolveRelative(spec.source_file, p.Scalar()));
    if (!fs::exists(spec.plugins.back()))
      throw source.error("plugins", p, "plugin not found: " + spec.plugins.back());
    try {
      loadControllerPlugin(spec.plugins.back(), registry);
    } catch (const std::runtime_error& e) {
      throw source.error("plugins", p, e.what());
    }
  }
}

// Each element of a list section (boxes, walls) read through `schema`; errors name the list.
template <class T>
std::vector<T> readList(MapReader& parent, const std::string& name, const Schema<T>& schema) {
  std::vector<T> items;
  const std::string key = parent.keyOf(name);
  for (const YAML::Node& n : parent.sequence(name)) {
    MapReader r(parent.sourcePtr(), n, key);
    items.push_back(readFields(r, schema));
    r.finish();
  }
  return items;
}

void readWorld(MapReader world, ScenarioSpec& spec, const LoadOptions& options) {
  spec.world.boxes = readList(world, "boxes", boxSchema());
  spec.world.walls = readList(world, "walls", wallSchema());
  const ParamSpec map_key = WorldMapSection::schema().specs().front();
  if (world.has(map_key.name)) {
    const std::string map_file =
        resolveRelative(spec.source_file, readFields(world, WorldMapSection::schema()).map);
    if (const std::string problem = inputFileProblem(map_file); !problem.empty())
      throw world.error(map_key.name, problem == "not found"
                                          ? cat("map file not found: ", map_file)
                                          : cat("map file ", map_file, " ", problem));
    std::vector<std::string> map_warnings;
    try {
      spec.world.map = std::make_shared<const OccupancyMap>(
          loadRosMap(map_file, {options.strict, &map_warnings}));
    } catch (const ConfigError& e) {
      throw world.error(map_key.name, std::string("bad map: ") + e.what());
    }
    for (const std::string& w : map_warnings) spec.warnings.push_back(w);
    const auto& cells = spec.world.map->cells;
    if (std::find(cells.begin(), cells.end(), OccupancyMap::kFree) == cells.end())
      throw world.error(map_key.name,
                        cat("the map ", map_file, " has no free cell: no robot could drive in it"));
    spec.world.map_file = map_file;
  } else {
    world.consume(map_key.name);
  }
  world.finish();
}

// nav2_amcl's ROS plumbing keys are accepted so a nav2 parameter block pastes unchanged; they
// mean nothing in a simulation without ROS.
const std::set<std::string>& rosOnlyAmclKeys() {
  static const std::set<std::string> keys = {"base_frame_id",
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
  return keys;
}

void readInitialPose(MapReader& ar, const Pose2& start, AmclSpec& a) {
  const double xy = kWorldCoordinate.max, angle = kAngleRange.max;
  if (!ar.has("initial_pose")) {
    ar.consume("initial_pose");
    a.initial_pose = start;
    return;
  }
  // Read through a const node: the tree may be shared by other loads, and yaml-cpp's
  // non-const operator[] adds the key it looks up.
  const YAML::Node amcl = ar.node();
  if (!amcl["initial_pose"].IsMap()) {
    a.initial_pose = ar.pose("initial_pose", xy, angle);
    a.initial_pose_from_start = {false, false, false};
    return;
  }
  MapReader ip = ar.map("initial_pose");  // nav2's form: {x, y, z, yaw}
  a.initial_pose_from_start = {!ip.has("x"), !ip.has("y"), !ip.has("yaw")};
  a.initial_pose = {ip.number("x", start.x, -xy, xy), ip.number("y", start.y, -xy, xy),
                    ip.number("yaw", start.theta, -angle, angle)};
  ip.number("z", 0.0, -xy, xy);
  ip.finish();
}

// `record_particles` Hz as ticks between samples. Like `laser.record` it is formsim's own key
// beside nav2's; it is mirrored into the resolved scenario only when given (optionalFlag).
std::uint64_t readParticleRecording(MapReader& ar, double physics_rate) {
  const char* key = "record_particles";
  if (!ar.has(key)) {
    ar.consume(key);
    return 0;
  }
  const double hz = ar.number(key, 0.0, 0.0, physics_rate);
  if (hz == 0.0) return 0;
  // Time is the integer tick: a sample every whole number of ticks, at the record's instant.
  const double every = physics_rate / hz;
  if (!(every <= 1e12) || std::abs(every - std::round(every)) > 1e-9 * every)
    throw ar.error(key, cat("must divide the physics rate (", formatNumber(physics_rate),
                            " Hz) into a whole number of ticks, got ", formatNumber(hz),
                            " Hz; e.g. ", formatNumber(physics_rate / 4.0), " Hz"));
  return static_cast<std::uint64_t>(std::llround(every));
}

AmclSpec readAmcl(MapReader ar, const Pose2& start, double physics_rate, double map_resolution) {
  AmclSpec a;
  a.record_particles_every = readParticleRecording(ar, physics_rate);
  a.params = readFields(ar, AmclParams::schema(), AmclParams{}, rosOnlyAmclKeys());
  // The likelihood field tells poses apart only down to a cell: a spread below one is met by a
  // cloud that collapsed onto a few copies (particle depletion), not by what the scans say.
  if (a.params.localized_max_position_std < map_resolution)
    throw ar.error(
        "localized_max_position_std",
        cat(ar.has("localized_max_position_std") ? "" : "the default: ", "a position std of ",
            formatNumber(a.params.localized_max_position_std), " m (variance ",
            formatNumber(a.params.localized_max_position_std * a.params.localized_max_position_std),
            " m^2) is below the sensing grid's cell of ", formatNumber(map_resolution),
            " m: the laser cannot tell poses that close apart, so the bound could "
            "only be met by a collapsed particle cloud; use at least ",
            formatNumber(map_resolution), " m"));
  readInitialPose(ar, start, a);
  // nav2_amcl's defaults: 0.5 m and pi/12 rad standard deviations.
  const std::vector<double> cov = ar.has("initial_cov") ? ar.numbers("initial_cov", 3)
                                                        : std::vector<double>{0.25, 0.25, 0.0685};
  if (!ar.has("initial_cov")) ar.consume("initial_cov");
  for (double c : cov) {
    if (c < 0.0) throw ar.error("initial_cov", "variances must be >= 0");
    if (c > 1e12) throw ar.error("initial_cov", "variances must be <= 1e12");
  }
  a.initial_cov = Eigen::Vector3d(cov[0], cov[1], cov[2]).asDiagonal();
  a.global_localization = ar.boolean("global_localization", false);
  ar.finish();
  return a;
}

// `localization.until_localized` and its keys, checked against the robot's localizer, laser
// and body once those are read.
void checkGate(MapReader& lr, const RobotSpec& rs) {
  const LocalizationGateParams& g = *rs.gate;
  if (g.until_localized == "explore" && !rs.laser)
    throw lr.error("until_localized",
                   "explore steers away from laser returns: add robots." + rs.name + ".laser");
  if (rs.localization != LocalizationKind::kAmcl)
    throw lr.error(
        "until_localized",
        cat("needs a localizer that says when it is localized (kind: amcl); ",
            toString(rs.localization), " is never lost, so there is nothing to wait for"));
  if (g.rotate_speed > rs.body.maxAngularSpeed() * (1.0 + 1e-12))
    throw lr.error("rotate_speed", cat("out of range: the robot turns at most ",
                                       formatNumber(rs.body.maxAngularSpeed()), " rad/s, got ",
                                       formatNumber(g.rotate_speed)));
  if (g.explore_speed > rs.body.maxSpeed() * (1.0 + 1e-12))
    throw lr.error("explore_speed",
                   cat("out of range: the robot drives at most ", formatNumber(rs.body.maxSpeed()),
                       " m/s, got ", formatNumber(g.explore_speed)));
  const AmclParams& a = rs.amcl->params;
  if (g.watch_kidnapping && (a.recovery_alpha_slow == 0.0 || a.recovery_alpha_fast == 0.0))
    throw lr.error(
        "watch_kidnapping",
        "AMCL's recovery is off (amcl.recovery_alpha_slow or recovery_alpha_fast is 0), so its "
        "recovery signal is always 0 and a kidnapping would never be seen: set both (e.g. 0.001 "
        "and 0.1), or watch_kidnapping: false");
}

// localization (a kind, or a map of the kind and the gate's keys), laser and amcl: what the
// robot senses, how it localises and whether it waits to trust its estimate.
void readSensing(MapReader& r, RobotSpec& rs, double physics_rate, double map_resolution) {
  const std::vector<std::string> kinds(kLocalizationNames.begin(), kLocalizationNames.end());
  const std::string def(toString(rs.localization));
  std::optional<MapReader> loc;
  // Through a const node: yaml-cpp's non-const operator[] would add the key it looks up.
  const YAML::Node robot = r.node();
  if (r.has("localization") && robot["localization"].IsMap()) {
    loc.emplace(r.map("localization"));
    rs.localization = *parseLocalizationKind(loc->choice("kind", def, kinds));
    const auto& gate = LocalizationGateParams::schema();
    bool any = false;
    std::vector<std::string> keys;
    for (const ParamSpec& p : gate.specs()) {
      any = any || loc->has(p.name);
      keys.push_back(p.name);
    }
    if (any) rs.gate = readFields(*loc, gate);
    loc->finish(keys);
  } else {
    rs.localization = *parseLocalizationKind(r.choice("localization", def, kinds));
  }
  if (r.has("laser")) {
    MapReader lr = r.map("laser");
    rs.record_scans = lr.boolean("record", false);
    rs.laser = readFields(lr, LaserParams::schema());
    lr.finish();
  } else {
    r.consume("laser");
  }
  if (rs.localization == LocalizationKind::kAmcl) {
    if (!rs.laser)
      throw r.error("localization", "amcl needs a laser: add robots." + rs.name + ".laser");
    rs.amcl = readAmcl(r.map("amcl"), rs.start, physics_rate, map_resolution);
  } else if (r.has("amcl")) {
    throw r.error("amcl", "amcl parameters need localization: amcl");
  } else {
    r.consume("amcl");
  }
  if (rs.gate) checkGate(*loc, rs);
}

const ControllerInfo& readController(MapReader c, const ControllerRegistry& registry,
                                     RobotSpec& rs) {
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
  return *info;
}

// safety_filter: the barrier filter's parameters, checked against the robot's own body and
// sensors (whether it can hear anyone is checked once every robot is read).
void readSafetyFilter(MapReader& r, RobotSpec& rs) {
  if (!r.has("safety_filter")) {
    r.consume("safety_filter");
    return;
  }
  MapReader fr = r.map("safety_filter");
  const BarrierFilterParams f = readFields(fr, BarrierFilterParams::schema());
  // Two bodies whose look-ahead points keep D_s apart cannot touch only if D_s covers both
  // bodies' half diagonals and look-aheads.
  const double needed = std::hypot(rs.body.length, rs.body.width) + 2.0 * f.look_ahead;
  if (f.safe_distance < needed)
    throw fr.error(
        "safe_distance",
        cat("safe_distance ", formatNumber(f.safe_distance),
            " m is smaller than the robot's body: two bodies of diagonal ",
            formatNumber(std::hypot(rs.body.length, rs.body.width)), " m with look-ahead ",
            formatNumber(f.look_ahead), " m can touch below ", formatNumber(needed), " m"));
  if (f.use_laser && !rs.laser)
    throw fr.error("use_laser", "use_laser needs a laser: add robots." + rs.name + ".laser");
  fr.finish();
  rs.safety_filter = f;
}

RobotSpec readRobot(MapReader r, const std::string& name, const ScenarioSpec& spec,
                    const ControllerRegistry& registry) {
  const std::string& scenario_file = spec.source_file;
  RobotSpec rs;
  rs.name = name;
  rs.start = r.pose("start", kWorldCoordinate.max, kAngleRange.max);
  rs.body = readSection<VolksbotParams>(r.map("body"));
  if (const std::string problem = startProblem(spec.world, rs); !problem.empty())
    throw r.error("start", problem);
  rs.encoders = readEncoders(r.map("encoders"));
  // AMCL localises in the scenario's ROS map, else in the walls rasterised (buildWorld).
  readSensing(r, rs, 1.0 / spec.dt,
              spec.world.map ? spec.world.map->resolution : kRasterResolution);
  rs.leader = r.text("leader", "");
  if (!rs.leader.empty()) checkRobotReference(r, "leader", rs.leader);
  if (r.has("formation")) {
    if (rs.leader.empty())
      throw r.error("formation", "a formation is measured from the robot's leader: give it one");
    MapReader fr = r.map("formation");
    rs.formation = readFields(fr, FormationSpec::schema());
    fr.finish();
  } else {
    r.consume("formation");
  }
  if (r.has("path")) {
    rs.path = readPath(r.map("path"), scenario_file);
  } else {
    r.consume("path");
  }
  readSafetyFilter(r, rs);
  const ControllerInfo& info = readController(r.map("controller"), registry, rs);
  if (info.needs_path && !rs.path)
    throw r.error("path", "controller '" + rs.controller_type + "' needs a path");
  if (info.needs_leader && rs.leader.empty())
    throw r.error("leader", "controller '" + rs.controller_type + "' needs a leader");
  r.finish();
  return rs;
}

// A robot's name is its key under robots:, so the error is at the key's line; a robot that
// only --set gives is named as the --set that made it.
void checkRobotName(const MapReader& robots, const std::string& name) {
  const std::string problem = robotNameProblem(name);
  if (problem.empty()) return;
  const std::string key = robots.keyOf(name);
  for (const std::string& k : robots.source().overridden)
    if (k == key || k.rfind(key + ".", 0) == 0) throw robots.source().setError(k, key, problem);
  throw robots.keyError(name, problem);
}

void readRobots(MapReader& top, ScenarioSpec& spec, const ControllerRegistry& registry) {
  MapReader robots = top.map("robots");
  auto entries = top.entries("robots");
  if (entries.empty()) throw top.error("robots", "a scenario needs at least one robot");
  spec.robots.reserve(entries.size());
  for (auto& [name, r] : entries) {
    checkRobotName(robots, name);
    spec.robots.push_back(readRobot(std::move(r), name, spec, registry));
  }
  // Robots that do not collide with each other may share a start (the thesis's P(0,0)).
  if (const auto pair = spec.world.robot_collisions ? overlappingStarts(spec.robots) : std::nullopt)
    throw robots.map(spec.robots[pair->second].name)
        .error("start", "the robot's body overlaps robot '" + spec.robots[pair->first].name +
                            "' at the start (" + spec.robots[pair->first].name + " starts at " +
                            formatNumber(spec.robots[pair->first].start.x) + ", " +
                            formatNumber(spec.robots[pair->first].start.y) + ")");
  checkFormationGraph(spec, robots);
  checkControllers(spec, robots, registry);
  // A filter hears only the other filtered robots' announcements (and sees its laser).
  const auto filtered =
      std::count_if(spec.robots.begin(), spec.robots.end(),
                    [](const RobotSpec& r) { return r.safety_filter.has_value(); });
  for (const RobotSpec& r : spec.robots)
    if (r.safety_filter && filtered < 2 && !r.safety_filter->use_laser)
      throw robots.map(r.name).error(
          "safety_filter",
          "the filter can hear nobody: no other robot has a safety_filter to announce its pose, "
          "and use_laser is false");
}

// What lasers see and AMCL localises in is built only when some robot has a laser.
// The raster itself is made on first use (validate never makes it); its size is checked now.
void buildSensing(ScenarioSpec& spec, MapReader& world) {
  const bool any_laser = std::any_of(spec.robots.begin(), spec.robots.end(),
                                     [](const RobotSpec& r) { return r.laser.has_value(); });
  if (any_laser && !spec.world.map) {
    const double cells = rasterCells(spec.world);
    if (!(cells <= kMaxGridCells))
      throw world.error(
          spec.world.walls.empty() ? "boxes" : "walls",
          cat("a laser needs these walls and boxes as a grid of 5 cm cells, and it "
              "would have ",
              formatNumber(cells), " cells, more than the ", formatNumber(kMaxGridCells),
              " a grid may have (about 9 bytes a cell); make the world smaller or "
              "give it as a ROS map with coarser cells"));
  }
  spec.built_world = buildWorld(spec.world, any_laser);
}

void readLinks(MapReader& top, ScenarioSpec& spec) {
  const auto index = robotIndices(spec);
  for (const YAML::Node& l : top.sequence("links")) {
    MapReader lr(top.sourcePtr(), l, "links");
    ScenarioSpec::LinkOverride o;
    o.from = lr.text("from", "");
    o.to = lr.text("to", "");
    checkRobotReference(lr, "from", o.from);
    checkRobotReference(lr, "to", o.to);
    const auto to = index.find(o.to);
    if (to == index.end() || spec.robots[to->second].leader != o.from)
      throw lr.error("to", "no formation link " + o.from + " -> " + o.to);
    o.params = readLink(lr, spec.dt, spec.network);
    lr.finish();
    spec.links.push_back(o);
  }
}

}  // namespace

namespace {

ScenarioSpec readScenario(const std::shared_ptr<YamlSource>& source, YAML::Node& root,
                          const LoadOptions& options, ControllerRegistry& registry) {
  ResolvedMap resolved = ResolvedMap::root();
  MapReader top(source, root, "", resolved);
  ScenarioSpec spec;
  spec.source_file = source->file;
  readRunSettings(top, options, resolved, spec);
  loadPlugins(top, spec, registry);
  MapReader world = top.map("world");
  readWorld(world, spec, options);
  MapReader net = top.map("network");
  spec.network = readLink(net, spec.dt, LinkParams{});
  net.finish();
  readRobots(top, spec, registry);
  buildSensing(spec, world);
  readLinks(top, spec);
  top.finish();

  spec.resolved_yaml = writeYaml(resolved);
  return spec;
}

}  // namespace

std::string robotNameProblem(const std::string& name) {
  static const std::string kRule =
      "a robot name is a letter or '_', then letters, digits, '_' or '-', at most " +
      std::to_string(kMaxRobotNameLength) + " characters ([A-Za-z_][A-Za-z0-9_-]*)";
  const auto letter = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
  };
  const auto digitOrDash = [](char c) { return (c >= '0' && c <= '9') || c == '-'; };
  std::string why;
  if (name.empty()) {
    why = "the robot name is empty";
  } else if (name.size() > kMaxRobotNameLength) {
    why = cat("the robot name is ", name.size(), " characters long");
  } else if (!letter(name.front())) {
    why = cat("the robot name '", name, "' does not start with a letter or '_'");
  } else {
    for (char c : name)
      if (!letter(c) && !digitOrDash(c)) {
        const auto byte = static_cast<unsigned char>(c);
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", byte);
        why = byte >= 0x20 && byte < 0x7f ? cat("the robot name '", name, "' contains '", c, "'")
                                          : cat("the robot name '", name, "' contains the byte ",
                                                hex, " (not an ASCII letter, digit, '_' or '-')");
        break;
      }
  }
  // Why it matters, so that the rule does not look arbitrary.
  return why.empty() ? why
                     : cat(why, ": ", kRule,
                           ", since it names an HDF5 group, a --set key and a JSON string");
}

bool isValidRobotName(const std::string& name) { return robotNameProblem(name).empty(); }

ScenarioSpec withStarts(const ScenarioSpec& spec, const std::vector<Pose2>& starts) {
  ScenarioSpec moved = spec;
  for (std::size_t i = 0; i < moved.robots.size(); ++i) {
    RobotSpec& r = moved.robots[i];
    r.start = starts.at(i);
    if (r.amcl) {
      const std::array<double, 3> at = {r.start.x, r.start.y, r.start.theta};
      std::array<double*, 3> pose = {&r.amcl->initial_pose.x, &r.amcl->initial_pose.y,
                                     &r.amcl->initial_pose.theta};
      for (std::size_t k = 0; k < 3; ++k)
        if (r.amcl->initial_pose_from_start[k]) *pose[k] = at[k];
    }
    const std::string key = "robots." + r.name + ".start";
    if (!(std::abs(r.start.x) <= kWorldCoordinate.max &&
          std::abs(r.start.y) <= kWorldCoordinate.max))
      throw ConfigError(spec.source_file, 0, key,
                        cat("the moved start (", formatNumber(r.start.x), ", ",
                            formatNumber(r.start.y), ") is beyond the world's coordinates"));
    if (const std::string problem = startProblem(moved.world, r); !problem.empty())
      throw ConfigError(spec.source_file, 0, key, "the moved start: " + problem);
  }
  if (const auto pair =
          moved.world.robot_collisions ? overlappingStarts(moved.robots) : std::nullopt)
    throw ConfigError(spec.source_file, 0, "robots." + moved.robots[pair->second].name + ".start",
                      "the moved start overlaps robot '" + moved.robots[pair->first].name + "'");
  return moved;
}

ParsedScenario parseScenarioFile(const std::string& file) {
  return {file, loadYamlMap(file, "scenario")};
}

ParsedScenario parseScenarioText(const std::string& text, const std::string& file) {
  return {file, parseYamlMap(text, file, "scenario")};
}

ScenarioSpec loadScenario(const std::string& file, const LoadOptions& options,
                          ControllerRegistry& registry) {
  return loadScenario(parseScenarioFile(file), options, registry);
}

ScenarioSpec loadScenario(const ParsedScenario& scenario, const LoadOptions& options,
                          ControllerRegistry& registry) {
  const std::string& file = scenario.file;
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  // Overrides change a copy: the parsed tree is shared by every load from it (a sweep's
  // combinations). Without them the reader only reads it.
  YAML::Node root = options.overrides.empty() ? scenario.root : copyWithMarks(scenario.root);
  applyOverrides(root, options.overrides, source->overridden, &source->overridden_lines);
  try {
    return readScenario(source, root, options, registry);
  } catch (const ConfigError& e) {
    // Components (controllers, path generators, schemas' cross-field rules) report a value at
    // its node's line; one given by --set has no line in the file, so it is named as --set.
    if (e.file() != file) throw;
    if (const std::string set_key = source->overrideOf(e.key()); !set_key.empty())
      throw source->setError(set_key, e.key(), e.message());
    // A default that a --set of a sibling made invalid (beta against an overridden h).
    const std::string parent = e.key().substr(0, e.key().rfind('.') + 1);
    if (e.line() == 0 && !parent.empty())
      for (const std::string& k : source->overridden)
        if (k.rfind(parent, 0) == 0)
          throw ConfigError(file, 0, e.key(), cat(e.message(), " (with --set ", k, ")"));
    throw;
  }
}

}  // namespace formsim
