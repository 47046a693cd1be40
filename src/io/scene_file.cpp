#include "io/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/version.hpp"

namespace formsim {

namespace {

// A parameter table is a group of columns, one per parameter, one row per robot it describes.
// Each column says its ParamType in a `type` attribute, so that a reader without the schema
// (a plugin's controller) still gets the values back with their types.
constexpr std::array<const char*, 6> kTypeNames = {"number", "integer", "bool",
                                                   "string", "vector",  "points"};

std::string typeName(ParamType t) { return kTypeNames[static_cast<std::size_t>(t)]; }

std::optional<ParamType> parseType(const std::string& s) {
  for (std::size_t i = 0; i < kTypeNames.size(); ++i)
    if (s == kTypeNames[i]) return static_cast<ParamType>(i);
  return std::nullopt;
}

std::vector<std::uint64_t> rowsOf(const std::vector<std::size_t>& robots) {
  return {robots.begin(), robots.end()};
}

// ---- writing ----

void writeDoubles(const h5::Handle& g, const std::string& name, const std::vector<double>& v,
                  std::size_t cols = 0, const h5::StringAttrs& attrs = {}) {
  h5::writeMatrix(g, name, v, cols ? v.size() / cols : v.size(), cols, true, attrs);
}

void writeFlags(const h5::Handle& g, const std::string& name, const std::vector<bool>& v,
                const h5::StringAttrs& attrs = {}) {
  h5::writeU8(g, name, std::vector<std::uint8_t>(v.begin(), v.end()), true, attrs);
}

// Rows of the same parameters (every row declares the names of the first).
void writeParamTable(const h5::Handle& g, const std::vector<ParamSet>& rows) {
  if (rows.empty()) return;
  for (const auto& [name, first] : rows.front().values()) {
    std::vector<const ParamValue*> col;
    for (const ParamSet& r : rows) col.push_back(&r.value(name));
    // Each column is given its type as it is made (reopening it would read it back).
    const h5::StringAttrs type = {{"type", typeName(first.type)}};
    switch (first.type) {
      case ParamType::kNumber:
      case ParamType::kInteger: {
        std::vector<double> v;
        for (const ParamValue* p : col) v.push_back(p->number);
        writeDoubles(g, name, v, 0, type);
        break;
      }
      case ParamType::kBool: {
        std::vector<bool> v;
        for (const ParamValue* p : col) v.push_back(p->flag);
        writeFlags(g, name, v, type);
        break;
      }
      case ParamType::kString: {
        std::vector<std::string> v;
        for (const ParamValue* p : col) v.push_back(p->text);
        h5::writeStrings(g, name, v, type);
        break;
      }
      case ParamType::kVector:
      case ParamType::kPoints: {
        // Ragged: row i is values[offset[i], offset[i + 1]).
        const h5::Handle c = h5::createGroup(g, name);
        std::vector<double> values;
        std::vector<std::uint64_t> offset{0};
        for (const ParamValue* p : col) {
          values.insert(values.end(), p->vec.begin(), p->vec.end());
          offset.push_back(values.size());
        }
        writeDoubles(c, "values", values);
        h5::writeU64(c, "offset", offset);
        h5::writeAttr(c, "type", typeName(first.type));
        break;
      }
    }
  }
}

template <class T>
void writeStructTable(const h5::Handle& g, const std::vector<const T*>& rows) {
  std::vector<ParamSet> sets;
  for (const T* t : rows) sets.push_back(T::schema().params(*t));
  writeParamTable(g, sets);
}

// A table of the robots that have the optional section `member`: `robot` (rows of the robot
// table) and `params`, one row each. `always`: written even when no robot has one (lasers, which
// scenes have always had); otherwise absent then, so that the scene of a run without the
// section is the file it was before the section existed.
template <class T>
void writeRobotTable(const h5::Handle& g, const std::string& name, const Scene& scene,
                     std::optional<T> RobotSpec::*member, bool always) {
  std::vector<std::size_t> with;
  std::vector<const T*> rows;
  for (std::size_t i = 0; i < scene.robots.size(); ++i)
    if (const std::optional<T>& v = scene.robots[i].*member) {
      with.push_back(i);
      rows.push_back(&*v);
    }
  if (with.empty() && !always) return;
  const h5::Handle t = h5::createGroup(g, name);
  h5::writeU64(t, "robot", rowsOf(with));
  writeStructTable(h5::createGroup(t, "params"), rows);
}

void writeOutages(const h5::Handle& g, const std::vector<const LinkParams*>& links) {
  std::vector<std::uint64_t> begin, end, offset{0};
  for (const LinkParams* l : links) {
    for (const Outage& o : l->outages) {
      begin.push_back(o.begin);
      end.push_back(o.end);
    }
    offset.push_back(begin.size());
  }
  h5::writeU64(g, "outage_begin", begin);
  h5::writeU64(g, "outage_end", end);
  h5::writeU64(g, "outage_offset", offset);
}

void writeRobots(const h5::Handle& s, const Scene& scene) {
  const h5::Handle g = h5::createGroup(s, "robots");
  std::vector<std::string> names, localization, controller, leader;
  std::vector<double> start;
  std::vector<std::uint64_t> control_every;
  std::vector<bool> record_scans;
  std::vector<const VolksbotParams*> body;
  std::vector<const EncoderParams*> encoders;
  std::vector<std::size_t> with_amcl;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const RobotSpec& r = scene.robots[i];
    names.push_back(r.name);
    start.insert(start.end(), {r.start.x, r.start.y, r.start.theta});
    localization.emplace_back(toString(r.localization));
    controller.push_back(r.controller_type);
    control_every.push_back(static_cast<std::uint64_t>(r.control_every));
    leader.push_back(r.leader);
    record_scans.push_back(r.record_scans);
    body.push_back(&r.body);
    encoders.push_back(&r.encoders);
    if (r.amcl) with_amcl.push_back(i);
  }
  h5::writeStrings(g, "name", names);
  writeDoubles(g, "start", start, 3);
  h5::writeStrings(g, "localization", localization);
  h5::writeStrings(g, "controller", controller);
  h5::writeU64(g, "control_every", control_every);
  h5::writeStrings(g, "leader", leader);
  writeFlags(g, "record_scans", record_scans);
  writeStructTable(h5::createGroup(g, "body"), body);
  writeStructTable(h5::createGroup(g, "encoders"), encoders);

  // Lasers, AMCL, the formations the scenario gives (robots.<name>.formation) and safety
  // filters: tables of the robots that have one, `robot` indexing the rows above.
  writeRobotTable(g, "laser", scene, &RobotSpec::laser, true);
  writeRobotTable(g, "formation", scene, &RobotSpec::formation, false);
  writeRobotTable(g, "safety_filter", scene, &RobotSpec::safety_filter, false);
  writeRobotTable(g, "localization_gate", scene, &RobotSpec::gate, false);

  const h5::Handle amcl = h5::createGroup(g, "amcl");
  h5::writeU64(amcl, "robot", rowsOf(with_amcl));
  std::vector<const AmclParams*> params;
  std::vector<double> pose, cov;
  std::vector<bool> global;
  std::vector<std::uint64_t> every;
  for (const std::size_t i : with_amcl) {
    const AmclSpec& a = *scene.robots[i].amcl;
    params.push_back(&a.params);
    pose.insert(pose.end(), {a.initial_pose.x, a.initial_pose.y, a.initial_pose.theta});
    for (int k = 0; k < 9; ++k) cov.push_back(a.initial_cov(k / 3, k % 3));
    global.push_back(a.global_localization);
    every.push_back(a.record_particles_every);
  }
  writeStructTable(h5::createGroup(amcl, "params"), params);
  writeDoubles(amcl, "initial_pose", pose, 3);
  writeDoubles(amcl, "initial_cov", cov, 9);
  writeFlags(amcl, "global_localization", global);
  h5::writeU64(amcl, "record_particles_every", every);

  // Controllers: one table per type, since each type declares its own parameters.
  std::map<std::string, std::vector<std::size_t>> by_type;
  for (std::size_t i = 0; i < scene.robots.size(); ++i)
    by_type[scene.robots[i].controller_type].push_back(i);
  const h5::Handle controllers = h5::createGroup(s, "controllers");
  for (const auto& [type, robots] : by_type) {
    const h5::Handle c = h5::createGroup(controllers, type);
    h5::writeU64(c, "robot", rowsOf(robots));
    std::vector<ParamSet> sets;
    for (const std::size_t i : robots) sets.push_back(scene.robots[i].controller_params);
    writeParamTable(h5::createGroup(c, "params"), sets);
  }
}

void writeWorld(const h5::Handle& s, const WorldSpec& world) {
  const h5::Handle g = h5::createGroup(s, "world");
  h5::writeAttr(g, "robot_collisions", std::uint64_t{world.robot_collisions});
  h5::writeAttr(g, "step_every_body", std::uint64_t{world.step_every_body});
  h5::writeAttr(g, "velocity_iterations",
                static_cast<std::uint64_t>(world.solver.velocity_iterations));
  h5::writeAttr(g, "position_iterations",
                static_cast<std::uint64_t>(world.solver.position_iterations));
  h5::writeAttr(g, "continuous", std::uint64_t{world.solver.continuous});
  h5::writeAttr(g, "map_file", world.map_file);

  const h5::Handle boxes = h5::createGroup(g, "boxes");
  std::vector<double> center, size, angle;
  for (const WorldSpec::Box& b : world.boxes) {
    center.insert(center.end(), {b.center.x(), b.center.y()});
    size.insert(size.end(), {b.size.x(), b.size.y()});
    angle.push_back(b.angle);
  }
  writeDoubles(boxes, "center", center, 2);
  writeDoubles(boxes, "size", size, 2);
  writeDoubles(boxes, "angle", angle);

  const h5::Handle walls = h5::createGroup(g, "walls");
  std::vector<double> points;
  std::vector<std::uint64_t> offset{0};
  std::vector<bool> closed;
  for (const WorldSpec::Wall& w : world.walls) {
    for (const Vec2& p : w.points) points.insert(points.end(), {p.x(), p.y()});
    offset.push_back(points.size() / 2);
    closed.push_back(w.closed);
  }
  writeDoubles(walls, "points", points, 2);
  h5::writeU64(walls, "offset", offset);
  writeFlags(walls, "closed", closed);

  if (!world.map) return;
  // The grid itself, as the ROS message holds it: a reader never opens the map file.
  const OccupancyMap& m = *world.map;
  const h5::Handle grid = h5::createGroup(g, "grid");
  h5::writeAttr(grid, "width", static_cast<std::uint64_t>(m.width));
  h5::writeAttr(grid, "height", static_cast<std::uint64_t>(m.height));
  h5::writeAttr(grid, "resolution", m.resolution);
  h5::writeAttr(grid, "origin_x", m.origin.x);
  h5::writeAttr(grid, "origin_y", m.origin.y);
  h5::writeAttr(grid, "origin_theta", m.origin.theta);
  h5::writeI8(grid, "cells", m.cells, static_cast<std::size_t>(m.height),
              static_cast<std::size_t>(m.width), true);
}

void writeNetwork(const h5::Handle& s, const Scene& scene) {
  const h5::Handle g = h5::createGroup(s, "network");
  const h5::Handle def = h5::createGroup(g, "default");
  writeStructTable(h5::createGroup(def, "params"), std::vector<const LinkParams*>{&scene.network});
  writeOutages(def, {&scene.network});

  const h5::Handle links = h5::createGroup(g, "links");
  std::vector<std::string> from, to;
  std::vector<const LinkParams*> params;
  for (const ScenarioSpec::LinkOverride& l : scene.links) {
    from.push_back(l.from);
    to.push_back(l.to);
    params.push_back(&l.params);
  }
  h5::writeStrings(links, "from", from);
  h5::writeStrings(links, "to", to);
  writeStructTable(h5::createGroup(links, "params"), params);
  writeOutages(links, params);
}

// ---- reading ----

// Reads one /scene, turning every failure into a ConfigError that names the file and the key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  ConfigError error(const std::string& key, const std::string& message) const {
    return ConfigError(file_, 0, key, message);
  }
  const std::string& file() const { return file_; }

  // `f()`, with libhdf5's failures (damage) reported at `key`.
  template <class F>
  auto at(const std::string& key, F&& f) const -> decltype(f()) {
    try {
      return f();
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw error(key, std::string("cannot be read (") + e.what() + ")");
    }
  }

  bool has(const h5::Handle& g, const std::string& name, const std::string& key) const {
    return at(key, [&] { return h5::exists(g, name); });
  }
  h5::Handle group(const h5::Handle& g, const std::string& name, const std::string& key) const {
    require(g, name, key);
    return at(key, [&] { return h5::openGroup(g, name); });
  }
  std::uint64_t u64Attr(const h5::Handle& g, const std::string& name,
                        const std::string& key) const {
    requireAttr(g, name, key);
    return at(key, [&] { return h5::readU64Attr(g, name); });
  }
  double doubleAttr(const h5::Handle& g, const std::string& name, const std::string& key) const {
    requireAttr(g, name, key);
    const double v = at(key, [&] { return h5::readDoubleAttr(g, name); });
    if (!std::isfinite(v)) throw error(key, "is not a finite number");
    return v;
  }
  std::string textAttr(const h5::Handle& g, const std::string& name, const std::string& key) const {
    requireAttr(g, name, key);
    return at(key, [&] { return h5::readStringAttr(g, name); });
  }

  // A column of `rows` rows of `cols` values (cols 0: 1-D).
  std::vector<double> doubles(const h5::Handle& g, const std::string& name, const std::string& key,
                              std::size_t rows, std::size_t cols = 0) const {
    require(g, name, key);
    const std::vector<double> v = at(key, [&] { return h5::readDoubles(g, name); });
    checkRows(v.size(), rows * (cols ? cols : 1), key);
    for (const double x : v)
      if (!std::isfinite(x)) throw error(key, "holds a value that is not a finite number");
    return v;
  }
  std::vector<std::uint64_t> u64s(const h5::Handle& g, const std::string& name,
                                  const std::string& key, std::optional<std::size_t> rows) const {
    require(g, name, key);
    const std::vector<std::uint64_t> v = at(key, [&] { return h5::readU64(g, name); });
    if (rows) checkRows(v.size(), *rows, key);
    return v;
  }
  std::vector<bool> flags(const h5::Handle& g, const std::string& name, const std::string& key,
                          std::size_t rows) const {
    require(g, name, key);
    const std::vector<std::uint8_t> v = at(key, [&] { return h5::readU8(g, name); });
    checkRows(v.size(), rows, key);
    return {v.begin(), v.end()};
  }
  std::vector<std::string> strings(const h5::Handle& g, const std::string& name,
                                   const std::string& key, std::optional<std::size_t> rows) const {
    require(g, name, key);
    const std::vector<std::string> v = at(key, [&] { return h5::readStrings(g, name); });
    if (rows) checkRows(v.size(), *rows, key);
    return v;
  }
  // The rows of a 1-D (or the first dimension of an N-D) dataset, without reading it.
  std::size_t rowsIn(const h5::Handle& g, const std::string& name, const std::string& key) const {
    require(g, name, key);
    const std::vector<std::uint64_t> shape = at(key, [&] { return h5::shapeOf(g, name); });
    if (shape.empty()) throw error(key, "is a scalar, expected a column");
    return static_cast<std::size_t>(shape[0]);
  }
  // Ragged offsets: rows + 1 entries, from 0 to `total`, never decreasing.
  std::vector<std::uint64_t> offsets(const h5::Handle& g, const std::string& name,
                                     const std::string& key, std::size_t rows,
                                     std::size_t total) const {
    const std::vector<std::uint64_t> o = u64s(g, name, key, rows + 1);
    if (o.front() != 0 || o.back() != total || !std::is_sorted(o.begin(), o.end()))
      throw error(key, "is not an offset column from 0 to " + std::to_string(total));
    return o;
  }

 private:
  void require(const h5::Handle& g, const std::string& name, const std::string& key) const {
    if (!has(g, name, key)) throw error(key, "missing");
  }
  void requireAttr(const h5::Handle& g, const std::string& name, const std::string& key) const {
    if (!at(key, [&] { return h5::hasAttr(g, name); })) throw error(key, "missing");
  }
  void checkRows(std::size_t got, std::size_t want, const std::string& key) const {
    if (got != want)
      throw error(key,
                  "holds " + std::to_string(got) + " values, expected " + std::to_string(want));
  }

  std::string file_;
};

// A table written by writeParamTable: `rows` ParamSets of the columns it holds.
std::vector<ParamSet> readParamTable(const Reader& rd, const h5::Handle& g, const std::string& key,
                                     std::size_t rows) {
  std::vector<ParamSet> sets(rows, ParamSet(rd.file(), key));
  for (const std::string& name : rd.at(key, [&] { return h5::children(g); })) {
    const std::string k = key + "/" + name;
    const h5::Handle obj = rd.at(k, [&] { return h5::openObject(g, name); });
    const auto type = parseType(rd.textAttr(obj, "type", k + "/type"));
    if (!type) throw rd.error(k + "/type", "is not a parameter type");
    std::vector<ParamValue> col(rows);
    for (ParamValue& v : col) v.type = *type;
    switch (*type) {
      case ParamType::kNumber:
      case ParamType::kInteger: {
        const std::vector<double> v = rd.doubles(g, name, k, rows);
        for (std::size_t i = 0; i < rows; ++i) col[i].number = v[i];
        break;
      }
      case ParamType::kBool: {
        const std::vector<bool> v = rd.flags(g, name, k, rows);
        for (std::size_t i = 0; i < rows; ++i) col[i].flag = v[i];
        break;
      }
      case ParamType::kString: {
        const std::vector<std::string> v = rd.strings(g, name, k, rows);
        for (std::size_t i = 0; i < rows; ++i) col[i].text = v[i];
        break;
      }
      case ParamType::kVector:
      case ParamType::kPoints: {
        const h5::Handle c = rd.group(g, name, k);
        const std::vector<double> values =
            rd.at(k + "/values", [&] { return h5::readDoubles(c, "values"); });
        const std::vector<std::uint64_t> o =
            rd.offsets(c, "offset", k + "/offset", rows, values.size());
        for (std::size_t i = 0; i < rows; ++i)
          col[i].vec.assign(values.begin() + static_cast<std::ptrdiff_t>(o[i]),
                            values.begin() + static_cast<std::ptrdiff_t>(o[i + 1]));
        break;
      }
    }
    for (std::size_t i = 0; i < rows; ++i) sets[i].set(name, std::move(col[i]));
  }
  return sets;
}

// Why `v` is not a value `spec` accepts, empty when it is one.
std::string refusal(const ParamSpec& spec, const ParamValue& v) {
  if (v.type != spec.def.type)
    return "is of type " + typeName(v.type) + ", expected " + typeName(spec.def.type);
  const auto outside = [&](double x) {
    return !std::isfinite(x) || !spec.inRange(x)
               ? formatNumber(x) + " is outside " + spec.rangeText()
               : std::string();
  };
  switch (v.type) {
    case ParamType::kInteger:
      if (v.number != std::floor(v.number)) return formatNumber(v.number) + " is not an integer";
      return outside(v.number);
    case ParamType::kNumber:
      return outside(v.number);
    case ParamType::kVector:
    case ParamType::kPoints:
      if (v.type == ParamType::kVector && spec.vec_size > 0 && v.vec.size() != spec.vec_size)
        return "holds " + std::to_string(v.vec.size()) + " values, expected " +
               std::to_string(spec.vec_size);
      if (v.type == ParamType::kPoints &&
          (v.vec.size() % 2 != 0 || v.vec.size() / 2 < spec.vec_size))
        return "is not a list of at least " + std::to_string(spec.vec_size) + " points";
      for (const double x : v.vec)
        if (const std::string why = outside(x); !why.empty()) return why;
      return "";
    case ParamType::kString:
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), v.text) == spec.choices.end())
        return "'" + v.text + "' is not one of " + spec.rangeText();
      return "";
    case ParamType::kBool:
      return "";
  }
  return "";
}

// A table of T (body, laser, AMCL, link), each row checked against T's schema as the loader
// checks a scenario; `names[i]` is the robot (or link) row i describes, for the message.
template <class T>
std::vector<T> readStructTable(const Reader& rd, const h5::Handle& g, const std::string& key,
                               const std::vector<std::string>& names) {
  const std::vector<ParamSet> sets = readParamTable(rd, g, key, names.size());
  std::vector<T> out;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    for (const ParamSpec& spec : T::schema().specs()) {
      if (!sets[i].has(spec.name)) throw rd.error(key + "/" + spec.name, "missing");
      if (const std::string why = refusal(spec, sets[i].value(spec.name)); !why.empty())
        throw rd.error(key + "/" + spec.name, names[i] + ": " + why);
    }
    out.push_back(T::schema().from(sets[i]));
  }
  return out;
}

// Row indices into the robot table, each robot at most once.
std::vector<std::size_t> robotRows(const Reader& rd, const h5::Handle& g, const std::string& key,
                                   std::size_t robots) {
  std::vector<std::size_t> rows;
  std::set<std::uint64_t> seen;
  for (const std::uint64_t i : rd.u64s(g, "robot", key + "/robot", std::nullopt)) {
    if (i >= robots || !seen.insert(i).second)
      throw rd.error(key + "/robot", "row " + std::to_string(i) + " is no robot or repeated");
    rows.push_back(static_cast<std::size_t>(i));
  }
  return rows;
}

std::vector<std::vector<Outage>> readOutages(const Reader& rd, const h5::Handle& g,
                                             const std::string& key, std::size_t links) {
  const std::vector<std::uint64_t> begin =
      rd.u64s(g, "outage_begin", key + "/outage_begin", std::nullopt);
  const std::vector<std::uint64_t> end =
      rd.u64s(g, "outage_end", key + "/outage_end", begin.size());
  const std::vector<std::uint64_t> o =
      rd.offsets(g, "outage_offset", key + "/outage_offset", links, begin.size());
  std::vector<std::vector<Outage>> out(links);
  for (std::size_t l = 0; l < links; ++l)
    for (std::uint64_t k = o[l]; k < o[l + 1]; ++k) {
      if (end[k] < begin[k]) throw rd.error(key + "/outage_end", "an outage ends before it begins");
      out[l].push_back({begin[k], end[k]});
    }
  return out;
}

// Reads a table writeRobotTable wrote into `member` of the robots it names (`names`: the robot
// table's), and returns their rows. An optional table that is absent, as in files from before
// its section existed, names none.
template <class T>
std::vector<std::size_t> readRobotTable(const Reader& rd, const h5::Handle& g,
                                        const std::string& name, const std::string& key,
                                        bool required, const std::vector<std::string>& names,
                                        Scene& scene, std::optional<T> RobotSpec::*member) {
  const std::string tkey = key + "/" + name;
  if (!required && !rd.has(g, name, tkey)) return {};
  const h5::Handle t = rd.group(g, name, tkey);
  const std::vector<std::size_t> with = robotRows(rd, t, tkey, names.size());
  std::vector<std::string> of;
  for (const std::size_t i : with) of.push_back(names[i]);
  const std::vector<T> rows =
      readStructTable<T>(rd, rd.group(t, "params", tkey + "/params"), tkey + "/params", of);
  for (std::size_t k = 0; k < with.size(); ++k) scene.robots[with[k]].*member = rows[k];
  return with;
}

void readRobots(const Reader& rd, const h5::Handle& s, Scene& scene) {
  const std::string key = "scene/robots";
  const h5::Handle g = rd.group(s, "robots", key);
  const std::vector<std::string> names = rd.strings(g, "name", key + "/name", std::nullopt);
  const std::size_t n = names.size();
  std::set<std::string> unique(names.begin(), names.end());
  if (unique.size() != n) throw rd.error(key + "/name", "names a robot twice");
  const std::vector<double> start = rd.doubles(g, "start", key + "/start", n, 3);
  const auto localization = rd.strings(g, "localization", key + "/localization", n);
  const auto controller = rd.strings(g, "controller", key + "/controller", n);
  const auto control_every = rd.u64s(g, "control_every", key + "/control_every", n);
  const auto leader = rd.strings(g, "leader", key + "/leader", n);
  const auto record_scans = rd.flags(g, "record_scans", key + "/record_scans", n);
  const auto body =
      readStructTable<VolksbotParams>(rd, rd.group(g, "body", key + "/body"), key + "/body", names);
  const auto encoders = readStructTable<EncoderParams>(
      rd, rd.group(g, "encoders", key + "/encoders"), key + "/encoders", names);
  scene.robots.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    RobotSpec& r = scene.robots[i];
    r.name = names[i];
    r.start = {start[3 * i], start[3 * i + 1], start[3 * i + 2]};
    const auto kind = parseLocalizationKind(localization[i]);
    if (!kind) throw rd.error(key + "/localization", "'" + localization[i] + "' is no kind");
    r.localization = *kind;
    r.controller_type = controller[i];
    if (control_every[i] < 1 || control_every[i] > 1'000'000)
      throw rd.error(key + "/control_every", names[i] + ": out of range");
    r.control_every = static_cast<int>(control_every[i]);
    if (!leader[i].empty() && unique.count(leader[i]) == 0)
      throw rd.error(key + "/leader", names[i] + ": leader '" + leader[i] + "' is no robot");
    r.leader = leader[i];
    r.record_scans = record_scans[i];
    r.body = body[i];
    r.encoders = encoders[i];
  }

  const auto names_of = [&](const std::vector<std::size_t>& rows) {
    std::vector<std::string> out;
    for (const std::size_t i : rows) out.push_back(names[i]);
    return out;
  };
  readRobotTable(rd, g, "laser", key, true, names, scene, &RobotSpec::laser);
  for (const std::size_t i :
       readRobotTable(rd, g, "formation", key, false, names, scene, &RobotSpec::formation))
    if (scene.robots[i].leader.empty())
      throw rd.error(key + "/formation/robot",
                     names[i] + ": a formation for a robot without a leader");
  readRobotTable(rd, g, "safety_filter", key, false, names, scene, &RobotSpec::safety_filter);
  for (const std::size_t i :
       readRobotTable(rd, g, "localization_gate", key, false, names, scene, &RobotSpec::gate))
    if (scene.robots[i].localization != LocalizationKind::kAmcl)
      throw rd.error(key + "/localization_gate/robot",
                     names[i] + ": a localization gate for a robot without AMCL");

  const std::string akey = key + "/amcl";
  const h5::Handle amcl = rd.group(g, "amcl", akey);
  const std::vector<std::size_t> with_amcl = robotRows(rd, amcl, akey, n);
  const std::size_t a = with_amcl.size();
  const auto params = readStructTable<AmclParams>(rd, rd.group(amcl, "params", akey + "/params"),
                                                  akey + "/params", names_of(with_amcl));
  const auto pose = rd.doubles(amcl, "initial_pose", akey + "/initial_pose", a, 3);
  const auto cov = rd.doubles(amcl, "initial_cov", akey + "/initial_cov", a, 9);
  const auto global = rd.flags(amcl, "global_localization", akey + "/global_localization", a);
  const auto every = rd.u64s(amcl, "record_particles_every", akey + "/record_particles_every", a);
  for (std::size_t k = 0; k < a; ++k) {
    RobotSpec& r = scene.robots[with_amcl[k]];
    if (r.localization != LocalizationKind::kAmcl)
      throw rd.error(akey + "/robot", r.name + ": AMCL parameters for a robot without AMCL");
    AmclSpec spec;
    spec.params = params[k];
    spec.initial_pose = {pose[3 * k], pose[3 * k + 1], pose[3 * k + 2]};
    for (int c = 0; c < 9; ++c) spec.initial_cov(c / 3, c % 3) = cov[9 * k + c];
    spec.global_localization = global[k];
    spec.record_particles_every = every[k];
    r.amcl = spec;
  }
  for (const RobotSpec& r : scene.robots)
    if (r.localization == LocalizationKind::kAmcl && !r.amcl)
      throw rd.error(akey + "/robot", r.name + ": an AMCL robot without AMCL parameters");

  // One controller table per type; together they cover every robot of its type.
  const std::string ckey = "scene/controllers";
  const h5::Handle controllers = rd.group(s, "controllers", ckey);
  std::vector<bool> configured(n, false);
  for (const std::string& type : rd.at(ckey, [&] { return h5::children(controllers); })) {
    const std::string tkey = ckey + "/" + type;
    const h5::Handle c = rd.group(controllers, type, tkey);
    const std::vector<std::size_t> rows = robotRows(rd, c, tkey, n);
    const std::vector<ParamSet> sets =
        readParamTable(rd, rd.group(c, "params", tkey + "/params"), tkey + "/params", rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      RobotSpec& r = scene.robots[rows[k]];
      if (r.controller_type != type || configured[rows[k]])
        throw rd.error(tkey + "/robot", r.name + " has controller '" + r.controller_type + "'");
      r.controller_params = sets[k];
      configured[rows[k]] = true;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!configured[i])
      throw rd.error(ckey + "/" + scene.robots[i].controller_type,
                     "no parameters of robot " + names[i]);
}

void readWorld(const Reader& rd, const h5::Handle& s, WorldSpec& world) {
  const std::string key = "scene/world";
  const h5::Handle g = rd.group(s, "world", key);
  world.robot_collisions = rd.u64Attr(g, "robot_collisions", key + "/robot_collisions") != 0;
  world.step_every_body = rd.u64Attr(g, "step_every_body", key + "/step_every_body") != 0;
  // Files written before issue 25 ran Box2D's defaults.
  if (h5::hasAttr(g, "velocity_iterations")) {
    world.solver.velocity_iterations =
        static_cast<int>(rd.u64Attr(g, "velocity_iterations", key + "/velocity_iterations"));
    world.solver.position_iterations =
        static_cast<int>(rd.u64Attr(g, "position_iterations", key + "/position_iterations"));
    world.solver.continuous = rd.u64Attr(g, "continuous", key + "/continuous") != 0;
    for (const auto& [name, n] :
         {std::pair{"velocity_iterations", world.solver.velocity_iterations},
          std::pair{"position_iterations", world.solver.position_iterations}})
      if (n < 1 || n > 1000) throw rd.error(key + "/" + name, "not in [1, 1000]");
  }
  world.map_file = rd.textAttr(g, "map_file", key + "/map_file");

  const std::string bkey = key + "/boxes";
  const h5::Handle boxes = rd.group(g, "boxes", bkey);
  const std::size_t nb = rd.rowsIn(boxes, "angle", bkey + "/angle");
  const std::vector<double> a = rd.doubles(boxes, "angle", bkey + "/angle", nb);
  const std::vector<double> center = rd.doubles(boxes, "center", bkey + "/center", nb, 2);
  const std::vector<double> size = rd.doubles(boxes, "size", bkey + "/size", nb, 2);
  for (std::size_t i = 0; i < nb; ++i) {
    WorldSpec::Box b;
    b.center = {center[2 * i], center[2 * i + 1]};
    b.size = {size[2 * i], size[2 * i + 1]};
    if (b.size.x() <= 0.0 || b.size.y() <= 0.0)
      throw rd.error(bkey + "/size", "box " + std::to_string(i) + " has no positive size");
    b.angle = a[i];
    world.boxes.push_back(b);
  }

  const std::string wkey = key + "/walls";
  const h5::Handle walls = rd.group(g, "walls", wkey);
  const std::vector<bool> closed =
      rd.flags(walls, "closed", wkey + "/closed", rd.rowsIn(walls, "closed", wkey + "/closed"));
  const std::vector<double> points =
      rd.at(wkey + "/points", [&] { return h5::readDoubles(walls, "points"); });
  if (points.size() % 2 != 0) throw rd.error(wkey + "/points", "is not a list of [x, y]");
  const std::vector<std::uint64_t> o =
      rd.offsets(walls, "offset", wkey + "/offset", closed.size(), points.size() / 2);
  for (std::size_t i = 0; i < closed.size(); ++i) {
    WorldSpec::Wall w;
    w.closed = closed[i];
    for (std::uint64_t k = o[i]; k < o[i + 1]; ++k)
      w.points.emplace_back(points[2 * k], points[2 * k + 1]);
    if (w.points.size() < 2) throw rd.error(wkey + "/offset", "a wall of fewer than 2 points");
    world.walls.push_back(std::move(w));
  }

  if (!rd.has(g, "grid", key + "/grid")) return;
  const std::string gkey = key + "/grid";
  const h5::Handle grid = rd.group(g, "grid", gkey);
  OccupancyMap m;
  const std::uint64_t width = rd.u64Attr(grid, "width", gkey + "/width");
  const std::uint64_t height = rd.u64Attr(grid, "height", gkey + "/height");
  if (width == 0 || height == 0 ||
      static_cast<double>(width) * static_cast<double>(height) > kMaxGridCells)
    throw rd.error(gkey + "/width", "a grid of " + std::to_string(width) + " x " +
                                        std::to_string(height) + " cells");
  m.width = static_cast<int>(width);
  m.height = static_cast<int>(height);
  m.resolution = rd.doubleAttr(grid, "resolution", gkey + "/resolution");
  if (m.resolution <= 0.0) throw rd.error(gkey + "/resolution", "is not positive");
  m.origin = {rd.doubleAttr(grid, "origin_x", gkey + "/origin_x"),
              rd.doubleAttr(grid, "origin_y", gkey + "/origin_y"),
              rd.doubleAttr(grid, "origin_theta", gkey + "/origin_theta")};
  // The shape before the cells: a grid that disagrees with its size is refused unread.
  const std::string ckey = gkey + "/cells";
  if (!rd.has(grid, "cells", ckey)) throw rd.error(ckey, "missing");
  const std::vector<std::uint64_t> shape = rd.at(ckey, [&] { return h5::shapeOf(grid, "cells"); });
  if (shape != std::vector<std::uint64_t>{height, width})
    throw rd.error(ckey, "is not " + std::to_string(height) + " x " + std::to_string(width) +
                             " (height x width)");
  m.cells = rd.at(ckey, [&] { return h5::readI8(grid, "cells"); });
  world.map = std::make_shared<const OccupancyMap>(std::move(m));
}

void readNetwork(const Reader& rd, const h5::Handle& s, Scene& scene) {
  const std::string key = "scene/network";
  const h5::Handle g = rd.group(s, "network", key);
  const std::string dkey = key + "/default";
  const h5::Handle def = rd.group(g, "default", dkey);
  scene.network = readStructTable<LinkParams>(rd, rd.group(def, "params", dkey + "/params"),
                                              dkey + "/params", {"network"})
                      .at(0);
  scene.network.outages = readOutages(rd, def, dkey, 1).at(0);

  const std::string lkey = key + "/links";
  const h5::Handle links = rd.group(g, "links", lkey);
  const auto from = rd.strings(links, "from", lkey + "/from", std::nullopt);
  const auto to = rd.strings(links, "to", lkey + "/to", from.size());
  std::vector<std::string> names;
  for (std::size_t i = 0; i < from.size(); ++i) names.push_back(from[i] + " -> " + to[i]);
  const auto params = readStructTable<LinkParams>(rd, rd.group(links, "params", lkey + "/params"),
                                                  lkey + "/params", names);
  const auto outages = readOutages(rd, links, lkey, from.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (scene.robots.end() == std::find_if(scene.robots.begin(), scene.robots.end(),
                                           [&](const RobotSpec& r) { return r.name == to[i]; }))
      throw rd.error(lkey + "/to", "'" + to[i] + "' is no robot");
    ScenarioSpec::LinkOverride l{from[i], to[i], params[i]};
    l.params.outages = outages[i];
    scene.links.push_back(std::move(l));
  }
}

// "0.1.0" as numbers; nullopt for text that is no version.
std::optional<std::vector<unsigned long>> versionNumbers(const std::string& v) {
  std::vector<unsigned long> parts;
  std::size_t pos = 0;
  while (pos <= v.size()) {
    const std::size_t dot = std::min(v.find('.', pos), v.size());
    const std::string part = v.substr(pos, dot - pos);
    if (part.empty() || part.size() > 9 ||
        !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    parts.push_back(std::stoul(part));
    pos = dot + 1;
  }
  return parts;
}

}  // namespace

bool newerThanThisBuild(const std::string& version) {
  const auto file = versionNumbers(version);
  const auto build = versionNumbers(kVersion);
  return file && build && *file > *build;
}

Scene sceneOf(const ScenarioSpec& spec) {
  Scene s;
  s.formsim_version = kVersion;
  s.name = spec.name;
  s.seed = spec.seed;
  s.dt = spec.dt;
  s.max_ticks = spec.max_ticks;
  s.record_every = spec.record_every;
  s.record_events = spec.record_events;
  s.steady_after = spec.steady_after;
  s.robots = spec.robots;
  for (RobotSpec& r : s.robots) r.path.reset();
  s.world = spec.world;
  s.network = spec.network;
  s.links = spec.links;
  s.plugins = spec.plugins;
  return s;
}

void writeScene(const h5::Handle& parent, const Scene& scene) {
  const h5::Handle s = h5::createGroup(parent, "scene");
  h5::writeAttr(s, "scene_version", kSceneVersion);
  h5::writeAttr(s, "formsim_version", scene.formsim_version);
  h5::writeAttr(s, "name", scene.name);
  h5::writeAttr(s, "seed", scene.seed);
  h5::writeAttr(s, "dt", scene.dt);
  h5::writeAttr(s, "max_ticks", scene.max_ticks);
  h5::writeAttr(s, "record_every", static_cast<std::uint64_t>(scene.record_every));
  h5::writeAttr(s, "record_events", std::uint64_t{scene.record_events});
  h5::writeAttr(s, "steady_after", scene.steady_after);
  h5::writeStrings(s, "plugins", scene.plugins);
  writeRobots(s, scene);
  writeWorld(s, scene.world);
  writeNetwork(s, scene);
}

std::optional<Scene> readScene(const h5::Handle& parent, const std::string& file) {
  const Reader rd(file);
  if (!rd.has(parent, "scene", "scene")) return std::nullopt;
  const h5::Handle s = rd.group(parent, "scene", "scene");
  // The version first: a newer layout may hold anything below.
  const std::uint64_t version = rd.u64Attr(s, "scene_version", "scene/scene_version");
  if (version > kSceneVersion || version == 0)
    throw rd.error("scene/scene_version",
                   "layout " + std::to_string(version) + " is newer than this formsim " +
                       std::string(kVersion) + " reads (" + std::to_string(kSceneVersion) +
                       "): read it with a newer formsim");
  Scene scene;
  scene.formsim_version = rd.textAttr(s, "formsim_version", "scene/formsim_version");
  if (newerThanThisBuild(scene.formsim_version))
    throw rd.error("scene/formsim_version", "written by formsim " + scene.formsim_version +
                                                ", newer than this build (" + kVersion +
                                                "): read it with a newer formsim");
  scene.name = rd.textAttr(s, "name", "scene/name");
  scene.seed = rd.u64Attr(s, "seed", "scene/seed");
  scene.dt = rd.doubleAttr(s, "dt", "scene/dt");
  if (scene.dt <= 0.0) throw rd.error("scene/dt", "is not positive");
  scene.max_ticks = rd.u64Attr(s, "max_ticks", "scene/max_ticks");
  const std::uint64_t every = rd.u64Attr(s, "record_every", "scene/record_every");
  if (every < 1 || every > 1'000'000) throw rd.error("scene/record_every", "out of range");
  scene.record_every = static_cast<int>(every);
  scene.record_events = rd.u64Attr(s, "record_events", "scene/record_events") != 0;
  scene.steady_after = rd.doubleAttr(s, "steady_after", "scene/steady_after");
  scene.plugins = rd.strings(s, "plugins", "scene/plugins", std::nullopt);
  readRobots(rd, s, scene);
  readWorld(rd, s, scene.world);
  readNetwork(rd, s, scene);
  return scene;
}

void checkSceneRobots(const Scene& scene, const std::vector<std::string>& names,
                      const std::string& file, const std::string& key) {
  std::set<std::string> in_scene;
  for (const RobotSpec& r : scene.robots) in_scene.insert(r.name);
  for (const std::string& n : names)
    if (in_scene.erase(n) == 0)
      throw ConfigError(file, 0, key + "/" + n, "a robot the file's /scene does not describe");
  if (!in_scene.empty())
    throw ConfigError(file, 0, "scene/robots/name",
                      "robot '" + *in_scene.begin() + "' is described but has no " + key);
}

}  // namespace formsim
