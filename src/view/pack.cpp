#include "view/pack.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/config_error.hpp"
#include "io/file_kind.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "io/scene_file.hpp"
#include "io/sweep_file.hpp"
#include "view/json_writer.hpp"

namespace formsim::view {

namespace {

namespace fs = std::filesystem;

// What the page draws beside the run's datasets: each robot's true size and laser, and the
// static world, all from the run's /scene.
struct RobotScene {
  double length = VolksbotParams{}.length;  ///< m
  double width = VolksbotParams{}.width;    ///< m
  std::optional<LaserParams> laser;
};
struct PageScene {
  std::vector<std::string> order;  ///< robots in scenario (file) order
  std::map<std::string, RobotScene> robots;
  WorldSpec world;
  std::vector<std::string> warnings;
};

// A file written before /scene existed still gives a page, and the page says what it lacks.
PageScene pageScene(const std::optional<Scene>& scene) {
  PageScene page;
  if (!scene) {
    page.warnings.push_back(
        "the file has no /scene (written by a formsim before it recorded one): robots are "
        "drawn at the default size, without lasers, and no world (walls, boxes, map) is drawn");
    return page;
  }
  for (const RobotSpec& r : scene->robots) {
    page.order.push_back(r.name);
    page.robots[r.name] = {r.body.length, r.body.width, r.laser};
  }
  page.world = scene->world;
  return page;
}

// Rows [0, n) reduced to at most `cap` evenly strided rows, always keeping the last.
std::vector<std::size_t> strided(std::size_t n, std::size_t cap) {
  std::vector<std::size_t> rows;
  if (n == 0) return rows;
  const std::size_t step = std::max<std::size_t>(1, (n + cap - 1) / std::max<std::size_t>(cap, 1));
  for (std::size_t k = 0; k < n; k += step) rows.push_back(k);
  if (rows.back() != n - 1) rows.push_back(n - 1);
  return rows;
}

std::vector<double> pick(const std::vector<double>& v, std::size_t cols,
                         const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size() * cols);
  for (const std::size_t r : rows)
    for (std::size_t c = 0; c < cols; ++c) out.push_back(v[r * cols + c]);
  return out;
}

std::string textAttr(const h5::Handle& obj, const std::string& name) {
  return h5::hasAttr(obj, name) ? h5::readStringAttr(obj, name) : std::string();
}

// A dataset that must have `rows` rows of `cols` values, or nothing (a damaged or foreign
// file: the page leaves the series out rather than reading past it).
std::optional<std::vector<double>> series(const h5::Handle& g, const std::string& name,
                                          std::size_t rows, std::size_t cols) {
  if (!h5::exists(g, name)) return std::nullopt;
  std::vector<double> v = h5::readDoubles(g, name);
  if (v.size() != rows * cols) return std::nullopt;
  return v;
}

void writeLaser(JsonWriter& w, const LaserParams& l) {
  w.key("laser").beginObject();
  const double increment = l.beams > 1 ? l.fov / (l.beams - 1) : 0.0;
  w.key("angle_min").number(-0.5 * l.fov);
  w.key("increment").number(increment);
  w.key("beams").integer(static_cast<std::uint64_t>(std::max(l.beams, 0)));
  w.key("range_min").number(l.range_min);
  w.key("range_max").number(l.range_max);
  w.key("mount").numbers({l.mount.x, l.mount.y, l.mount.theta});
  w.endObject();
}

// Poses as f32 for a few robots, as i16 (about 1 mm over a 60 m world) for crowds.
void writePoses(JsonWriter& w, const std::vector<double>& v, std::size_t rows, bool compact) {
  if (compact)
    w.i16(v, {rows, 3});
  else
    w.f32(v, {rows, 3});
}

bool hasScans(const h5::Handle& g) { return h5::exists(g, "scan") && h5::exists(g, "scan_time"); }
bool hasParticles(const h5::Handle& g) {
  return h5::exists(g, "particle_time") && h5::exists(g, "particle_offset") &&
         h5::exists(g, "particle_pose");
}

// `budget`: bytes for this robot's scans (i16 ranges).
void writeScans(JsonWriter& w, const h5::Handle& g, const PackLimits& limits, std::size_t budget) {
  if (!hasScans(g)) return;
  const std::vector<double> t = h5::readDoubles(g, "scan_time");
  const std::vector<double> ranges = h5::readDoubles(g, "scan");
  if (t.empty() || ranges.size() % t.size() != 0) return;
  const std::size_t beams = ranges.size() / t.size();
  const std::size_t fit = std::max<std::size_t>(1, budget / std::max<std::size_t>(1, beams * 2));
  const std::vector<std::size_t> rows = strided(t.size(), std::min(limits.max_scans, fit));
  w.key("scans").beginObject();
  w.key("recorded").integer(t.size());
  w.key("time").f64(pick(t, 1, rows), {rows.size()});
  w.key("ranges").i16(pick(ranges, beams, rows), {rows.size(), beams});
  w.endObject();
}

// `budget`: bytes for this robot's particles (i16 x, y, theta and a u8 weight: 7 a particle).
void writeParticles(JsonWriter& w, const h5::Handle& g, const PackLimits& limits,
                    std::size_t budget) {
  if (!hasParticles(g)) return;
  const std::vector<double> t = h5::readDoubles(g, "particle_time");
  const std::vector<std::uint64_t> offset = h5::readU64(g, "particle_offset");
  const std::vector<double> pose = h5::readDoubles(g, "particle_pose");
  std::vector<double> weight;
  if (h5::exists(g, "particle_weight")) weight = h5::readDoubles(g, "particle_weight");
  const std::size_t total = pose.size() / 3;
  if (t.empty() || offset.size() != t.size() + 1 || pose.size() % 3 != 0 ||
      offset.back() != total || (!weight.empty() && weight.size() != total))
    return;
  // Sets of the sizes they have (capped), as many as the budget holds.
  const std::size_t per_set = std::min(limits.max_particles_per_frame, total / t.size() + 1);
  const std::size_t fit = std::max<std::size_t>(1, budget / (7 * per_set));
  const std::vector<std::size_t> frames =
      strided(t.size(), std::min(limits.max_particle_frames, fit));
  std::vector<double> kept_pose, kept_t;
  std::vector<std::uint8_t> kept_w;
  std::vector<std::uint32_t> kept_offset{0};
  for (const std::size_t k : frames) {
    const std::uint64_t b = offset[k], e = offset[k + 1];
    if (b > e || e > total) return;
    const std::size_t n = e - b;
    const std::size_t take = std::min(n, limits.max_particles_per_frame);
    double w_max = 0.0;
    for (std::uint64_t i = b; i < e && !weight.empty(); ++i) w_max = std::max(w_max, weight[i]);
    for (std::size_t j = 0; j < take; ++j) {
      // Evenly strided: particle j of `take` is the floor(j * n / take)-th of the set.
      const std::size_t i = b + j * n / take;
      for (int c = 0; c < 3; ++c) kept_pose.push_back(pose[i * 3 + c]);
      kept_w.push_back(weight.empty() || w_max <= 0.0
                           ? 255
                           : static_cast<std::uint8_t>(std::lround(255.0 * weight[i] / w_max)));
    }
    kept_t.push_back(t[k]);
    kept_offset.push_back(static_cast<std::uint32_t>(kept_w.size()));
  }
  w.key("particles").beginObject();
  w.key("recorded_frames").integer(t.size());
  w.key("time").f64(kept_t, {kept_t.size()});
  w.key("offset").u32(kept_offset, {kept_offset.size()});
  w.key("pose").i16(kept_pose, {kept_w.size(), 3});
  w.key("weight").u8(kept_w, {kept_w.size()});
  w.endObject();
}

// Intervals [begin, end) of the records where `flag` is set, as times.
void writeWaits(JsonWriter& w, const std::vector<double>& flag, const std::vector<double>& time) {
  w.key("waits").beginArray();
  for (std::size_t k = 0; k < flag.size(); ++k) {
    if (flag[k] == 0.0) continue;
    const std::size_t b = k;
    while (k + 1 < flag.size() && flag[k + 1] != 0.0) ++k;
    w.numbers({b > 0 ? time[b - 1] : 0.0, time[k]});
  }
  w.endArray();
}

void writeRobot(JsonWriter& w, const h5::Handle& root, const std::string& name,
                const RobotScene& rs, const std::vector<double>& time,
                const std::vector<std::size_t>& frames, bool detailed, bool compact,
                const PackLimits& limits, std::size_t layer_budget) {
  const h5::Handle g = h5::openGroup(root, "robots/" + name);
  const std::size_t n = time.size(), f = frames.size();
  w.beginObject();
  w.key("name").string(name);
  w.key("length").number(rs.length);
  w.key("width").number(rs.width);
  for (const char* a : {"controller", "localization", "leader", "formation_kind"})
    w.key(a).string(textAttr(g, a));
  for (const char* a : {"d_target", "band", "offset_x", "offset_y", "finish_time"})
    if (h5::hasAttr(g, a)) w.key(a).number(h5::readDoubleAttr(g, a));
  w.key("detailed").boolean(detailed);
  if (const auto p =
          h5::exists(g, "path") ? std::optional(h5::readDoubles(g, "path")) : std::nullopt;
      p && p->size() % 2 == 0)
    w.key("path").f32(*p, {p->size() / 2, 2});

  const auto truth = series(g, "truth", n, 3);
  if (truth) {
    w.key("truth");
    writePoses(w, pick(*truth, 3, frames), f, compact);
  }
  if (detailed) {
    const auto estimate = series(g, "estimate", n, 3);
    if (estimate) {
      w.key("estimate");
      writePoses(w, pick(*estimate, 3, frames), f, compact);
    }
    // The derived series as the run recorded them (sim/recorder.cpp), never recomputed here;
    // a file from before they were recorded lacks them, and the page says which it lacks.
    std::vector<std::string> not_recorded;
    if (const auto err = series(g, "localization_error", n, 1))
      w.key("localization_error").f32(pick(*err, 1, frames), {f});
    else if (estimate && textAttr(g, "localization") != "truth")  // truth: no error to show
      not_recorded.push_back("localization_error");
    if (const auto d = series(g, "formation_distance", n, 1))
      w.key("formation_distance").f32(pick(*d, 1, frames), {f});
    if (const auto target = series(g, "formation_target", n, 2)) {
      w.key("formation_target").f32(pick(*target, 2, frames), {f, 2});
      if (const auto d = series(g, "target_distance", n, 1))
        w.key("target_distance").f32(pick(*d, 1, frames), {f});
      else
        not_recorded.push_back("target_distance");
    }
    if (!not_recorded.empty()) {
      w.key("not_recorded").beginArray();
      for (const std::string& s : not_recorded) w.string(s);
      w.endArray();
    }
    if (rs.laser) writeLaser(w, *rs.laser);
    writeScans(w, g, limits, layer_budget);
    writeParticles(w, g, limits, layer_budget);
  }
  if (h5::exists(g, "contact_time")) {
    w.key("contacts").beginArray();
    for (const double t : h5::readDoubles(g, "contact_time")) w.number(t);
    w.endArray();
  }
  if (const auto waiting = series(g, "waiting", n, 1)) writeWaits(w, *waiting, time);
  w.endObject();
}

void writeMetrics(JsonWriter& w, const h5::Handle& root, const std::vector<std::string>& robots) {
  w.key("metrics").beginObject();
  for (const std::string& r : robots) {
    if (!h5::exists(root, "metrics/" + r)) continue;
    const h5::Handle m = h5::openGroup(root, "metrics/" + r);
    w.key(r).beginObject();
    for (const std::string& k : h5::children(m)) {
      const std::vector<double> v = h5::readDoubles(m, k);
      if (v.size() == 1) w.key(k).number(v[0]);
    }
    w.endObject();
  }
  w.endObject();
}

void writeWorld(JsonWriter& w, const WorldSpec& world) {
  w.key("world").beginObject();
  w.key("boxes").beginArray();
  for (const WorldSpec::Box& b : world.boxes) {
    w.beginObject();
    w.key("center").numbers({b.center.x(), b.center.y()});
    w.key("size").numbers({b.size.x(), b.size.y()});
    w.key("angle").number(b.angle);
    w.endObject();
  }
  w.endArray();
  w.key("walls").beginArray();
  for (const WorldSpec::Wall& wall : world.walls) {
    w.beginObject();
    w.key("closed").boolean(wall.closed);
    w.key("points").beginArray();
    for (const Vec2& p : wall.points) w.numbers({p.x(), p.y()});
    w.endArray();
    w.endObject();
  }
  w.endArray();
  if (world.map) {
    const OccupancyMap& m = *world.map;
    // Grey levels as map_server writes them: free white, occupied black, unknown grey.
    std::vector<std::uint8_t> grey(m.cells.size());
    for (std::size_t i = 0; i < grey.size(); ++i) {
      const int v = m.cells[i];
      grey[i] = v < 0 ? 205 : static_cast<std::uint8_t>(254 - std::min(v, 100) * 254 / 100);
    }
    w.key("map").beginObject();
    w.key("file").string(world.map_file);
    w.key("resolution").number(m.resolution);
    w.key("origin").numbers({m.origin.x, m.origin.y, m.origin.theta});
    w.key("width").integer(static_cast<std::uint64_t>(m.width));
    w.key("height").integer(static_cast<std::uint64_t>(m.height));
    w.key("cells").u8(grey,
                      {static_cast<std::size_t>(m.height), static_cast<std::size_t>(m.width)});
    w.endObject();
  }
  w.endObject();
}

// The replay of the run under `root` (a run file's root, or a sweep's /series/<index>).
void writeRun(JsonWriter& w, const h5::Handle& root, const PageScene& scene,
              const PackLimits& limits) {
  const std::vector<double> time = h5::readDoubles(root, "time");
  std::vector<std::string> robots;
  if (h5::exists(root, "robots")) robots = h5::children(h5::openGroup(root, "robots"));
  // Scenario order where the scenario knows every robot (leaders first, as written).
  if (!scene.order.empty() && std::all_of(robots.begin(), robots.end(), [&](const std::string& r) {
        return scene.robots.count(r) > 0;
      })) {
    std::vector<std::string> ordered;
    for (const std::string& r : scene.order)
      if (std::find(robots.begin(), robots.end(), r) != robots.end()) ordered.push_back(r);
    robots = ordered;
  }
  std::size_t cap =
      std::max<std::size_t>(1, limits.max_pose_samples / std::max<std::size_t>(robots.size(), 1));
  if (limits.max_frames > 0) cap = std::min(cap, limits.max_frames);
  const std::vector<std::size_t> frames = strided(time.size(), cap);
  const bool compact = robots.size() > limits.max_detailed_robots;
  // The layer budget, shared evenly by the scans and particle sets of the detailed robots.
  std::size_t layers = 0;
  for (std::size_t i = 0; i < robots.size() && i < limits.max_detailed_robots; ++i) {
    const h5::Handle g = h5::openGroup(root, "robots/" + robots[i]);
    layers += (hasScans(g) ? 1 : 0) + (hasParticles(g) ? 1 : 0);
  }
  const std::size_t layer_budget = limits.layer_bytes / std::max<std::size_t>(layers, 1);

  w.key("time").f64(pick(time, 1, frames), {frames.size()});
  w.key("recorded_samples").integer(time.size());
  w.key("frame_stride").integer(frames.size() > 1 ? frames[1] - frames[0] : 1);
  writeWorld(w, scene.world);
  w.key("robots").beginArray();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto it = scene.robots.find(robots[i]);
    writeRobot(w, root, robots[i], it != scene.robots.end() ? it->second : RobotScene{}, time,
               frames, i < limits.max_detailed_robots, compact, limits, layer_budget);
  }
  w.endArray();
  writeMetrics(w, root, robots);
  w.key("warnings").beginArray();
  for (const std::string& s : scene.warnings) w.string(s);
  if (compact)
    w.string(std::to_string(robots.size()) + " robots: series panels, estimates, scans and " +
             "particles for the first " + std::to_string(limits.max_detailed_robots) + " only");
  w.endArray();
}

}  // namespace

void checkViewInput(const std::string& path) {
  const std::string kind = fileKind(path);
  if (kind == "run") {
    readRunFile(path);  // reads and checks /scene
  } else if (kind == "sweep") {
    const SweepTable t = readSweepFile(path);
    for (const auto& [idx, ref] : t.series) readSeriesScene(ref.file, ref.object);
  } else {
    throw ConfigError(path, 0, "", "unknown formsim file kind '" + kind + "'");
  }
  h5::readEveryObject(path);
}

std::string packRunFile(const std::string& path, const PackLimits& limits) {
  const RunFileInfo info = readRunFile(path);  // refuses what is not a formsim run file
  const h5::Handle f = h5::openFile(path, false);
  const PageScene scene = pageScene(info.scene);
  JsonWriter w;
  w.beginObject();
  w.key("kind").string("run");
  w.key("provenance").beginObject();
  w.key("file").string(fs::path(path).filename().string());
  w.key("scenario_name").string(info.scenario_name);
  w.key("scenario_file").string(info.scenario_file);
  w.key("seed").integer(info.seed.value_or(0));
  w.key("formsim_version").string(info.formsim_version);
  w.key("git_revision").string(info.git_revision);
  w.key("dt").number(info.dt);
  w.key("ticks").integer(info.ticks);
  w.key("end_reason").string(info.end_reason ? std::string(toString(*info.end_reason)) : "");
  w.key("scenario_yaml").string(info.scenario_yaml);
  w.endObject();
  w.key("run").beginObject();
  writeRun(w, f, scene, limits);
  w.endObject();
  w.endObject();
  return w.take();
}

std::string packSweepFile(const std::string& path, const PackLimits& limits) {
  const SweepTable t = readSweepFile(path);
  JsonWriter w;
  w.beginObject();
  w.key("kind").string("sweep");
  w.key("provenance").beginObject();
  w.key("file").string(fs::path(path).filename().string());
  w.key("formsim_version").string(t.attrs.formsim_version);
  w.key("git_revision").string(t.attrs.git_revision);
  w.key("experiment_file").string(t.attrs.experiment_file);
  w.key("experiment_hash").string(t.attrs.experiment_hash);
  w.key("experiment").string(t.attrs.experiment);
  w.key("base_scenario").string(t.attrs.base_scenario);
  w.key("run_count").integer(t.attrs.run_count);
  w.key("shard").string(t.attrs.shard);
  w.endObject();

  const std::size_t n = t.rows.size();
  std::vector<double> index(n), seed(n), wall(n);
  for (std::size_t i = 0; i < n; ++i) {
    index[i] = static_cast<double>(t.rows[i].index);
    seed[i] = static_cast<double>(t.rows[i].seed);
    wall[i] = t.rows[i].wall_time;
  }
  w.key("rows").integer(n);
  w.key("index").f64(index, {n});
  w.key("seed").f64(seed, {n});
  w.key("wall_time").f64(wall, {n});
  for (const char* col : {"status", "cause", "message"}) {
    w.key(col).beginArray();
    for (const RunRow& r : t.rows)
      w.string(col[0] == 's'   ? std::string(toString(r.status))
               : col[0] == 'c' ? std::string(toString(r.cause()))
                               : r.message);
    w.endArray();
  }
  w.key("params").beginArray();
  for (std::size_t p = 0; p < t.param_keys.size(); ++p) {
    w.beginObject();
    w.key("key").string(t.param_keys[p]);
    w.key("numeric").boolean(t.param_numeric[p]);
    if (t.param_numeric[p]) {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = t.rows[i].params[p].number;
      w.key("values").f64(v, {n});
    } else {
      w.key("values").beginArray();
      for (const RunRow& r : t.rows) w.string(r.params[p].text);
      w.endArray();
    }
    w.endObject();
  }
  w.endArray();
  // Metric columns: the union over rows, NaN where a row lacks one (as the file stores them).
  std::vector<std::string> names;
  for (const RunRow& r : t.rows)
    for (const auto& [k, v] : r.metrics) names.push_back(k);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  w.key("metrics").beginObject();
  for (const std::string& k : names) {
    std::vector<double> v(n, std::nan(""));
    for (std::size_t i = 0; i < n; ++i)
      if (const auto it = t.rows[i].metrics.find(k); it != t.rows[i].metrics.end())
        v[i] = it->second;
    w.key(k).f64(v, {n});
  }
  w.endObject();

  // Each recorded series replays with its own run's /scene: a sweep that changes the world
  // draws the world of each run.
  w.key("series_recorded").integer(t.series.size());
  w.key("series").beginObject();
  if (!t.series.empty()) {
    PackLimits series_limits = limits;
    series_limits.max_frames = limits.series_frames;
    std::size_t kept = 0;
    for (const auto& [idx, ref] : t.series) {
      if (kept++ >= limits.max_series_runs) break;
      const h5::Handle f = h5::openFile(ref.file, false);
      const h5::Handle g = ref.object == "/" ? h5::openGroup(f, "/") : h5::openGroup(f, ref.object);
      w.key(std::to_string(idx)).beginObject();
      writeRun(w, g, pageScene(readSeriesScene(ref.file, ref.object)), series_limits);
      w.endObject();
    }
  }
  w.endObject();
  w.endObject();
  return w.take();
}

}  // namespace formsim::view
