#include "io/run_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/atomic_write.hpp"
#include "io/file_kind.hpp"
#include "io/h5.hpp"
#include "io/output_path.hpp"
#include "io/version.hpp"
#include "sim/series_catalog.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

// A dataset's `unit`, `description` and `rows` from sim/series_catalog.hpp, given to it as it is
// written, so the file says what each series is (one table; readers walk the file, not a copy
// of it). None for a name the catalog does not describe.
h5::StringAttrs describe(const std::string& name) {
  h5::StringAttrs attrs;
  if (const SeriesDescription* d = describeSeries(name)) {
    attrs.emplace_back("unit", d->unit);
    attrs.emplace_back("description", d->description);
    if (!d->rows.empty()) attrs.emplace_back("rows", d->rows);
  }
  return attrs;
}

// The average length of the names `name` gives for `items` (rounded up), for a group's size
// estimate.
template <typename Range, typename Name>
std::size_t meanLength(const Range& items, Name name) {
  std::size_t n = 0, total = 0;
  for (const auto& item : items) {
    total += name(item).size();
    ++n;
  }
  return n == 0 ? 0 : (total + n - 1) / n;
}

std::vector<std::string> childrenOf(const h5::Handle& root, const char* group) {
  return h5::exists(root, group) ? h5::children(h5::openGroup(root, group))
                                 : std::vector<std::string>{};
}

// The run's datasets and metrics under `group` (a run file's root, or a series part's).
void writeRunGroup(const h5::Handle& group, const RunResult& result, bool compress) {
  h5::writeMatrix(group, "time", result.time, result.time.size(), 0, compress, describe("time"));
  h5::Handle robots, metrics;
  std::size_t written = 0;
  for (const RobotResult& r : result.robots) {
    // Closing an object walks every dirty entry of libhdf5's metadata cache to flush its own
    // (evict-on-close), and the links of /robots and /metrics keep adding some: writing them
    // out every 8 robots keeps that walk short. A flush costs no system call while the driver
    // images the file (io/h5_driver.cpp), so it can come often.
    if (++written % 8 == 0) h5::flush(group);
    if (!robots.isOpen()) robots = h5::createGroup(group, "robots");
    const std::size_t links = r.series.size() + !r.path_xy.empty() + r.contact_time.has_value() +
                              r.waiting.has_value() + 4 * r.particle_clouds.has_value();
    h5::Handle g = h5::createGroup(
        robots, r.name, links,
        meanLength(r.series, [](const Series& s) -> const std::string& { return s.name; }));
    for (const auto& [k, v] : r.attrs) h5::writeAttr(g, k, v);
    for (const auto& [k, v] : r.number_attrs) h5::writeAttr(g, k, v);
    for (const Series& s : r.series)
      h5::writeMatrix(g, s.name, s.data, s.rows(), s.cols == 1 ? 0 : s.cols, compress,
                      describe(s.name));
    if (!r.path_xy.empty())
      h5::writeMatrix(g, "path", r.path_xy, r.path_xy.size() / 2, 2, false, describe("path"));
    // The opt-in series: only written when the scenario asked for them.
    if (r.contact_time)
      h5::writeMatrix(g, "contact_time", *r.contact_time, r.contact_time->size(), 0, compress,
                      describe("contact_time"));
    if (r.waiting) h5::writeU8(g, "waiting", *r.waiting, compress, describe("waiting"));
    if (const ParticleClouds* c = r.particle_clouds ? &*r.particle_clouds : nullptr) {
      h5::writeMatrix(g, "particle_time", c->time, c->time.size(), 0, compress,
                      describe("particle_time"));
      h5::writeU64(g, "particle_offset", c->offset, describe("particle_offset"));
      // Millions of rows at 25 Hz: always compressed, also in a run file.
      h5::writeFloats(g, "particle_pose", c->pose, c->pose.size() / 3, 3, true,
                      describe("particle_pose"));
      h5::writeFloats(g, "particle_weight", c->weight, c->weight.size(), 0, true,
                      describe("particle_weight"));
    }
    if (!metrics.isOpen()) metrics = h5::createGroup(group, "metrics");
    h5::Handle m = h5::createGroup(
        metrics, r.name, r.metrics.size(),
        meanLength(r.metrics, [](const auto& kv) -> const std::string& { return kv.first; }));
    for (const auto& [k, v] : r.metrics) h5::writeScalar(m, k, v);
  }
}

}  // namespace

void checkWritable(const std::string& path, bool force) { checkOutputPath(path, force); }

std::optional<Scene> readRunScene(const h5::Handle& root, const std::string& file) {
  std::optional<Scene> scene = readScene(root, file);
  if (!scene) return scene;
  checkSceneRobots(*scene, childrenOf(root, "robots"), file, "robots");
  checkSceneRobots(*scene, childrenOf(root, "metrics"), file, "metrics");
  return scene;
}

void writeRunFile(const std::string& path, const ScenarioSpec& spec, const RunResult& result,
                  bool force) {
  // No second check of `path` here: the exclusive rename is the check that cannot race.
  writeAtomically(
      path,
      [&](const std::string& tmp) {
        h5::Handle f = h5::createFile(tmp);
        writeRunGroup(f, result, false);
        writeScene(f, sceneOf(spec));
        // The root's attributes last: the resolved scenario (~670 KB for 1,000 robots) fills
        // the root's attribute heap, whose dirty blocks every close above would walk.
        h5::writeAttr(f, "formsim_version", std::string(kVersion));
        h5::writeAttr(f, "git_revision", std::string(kGitRevision));
        h5::writeAttr(f, "kind", std::string("run"));
        h5::writeAttr(f, "scenario_name", spec.name);
        h5::writeAttr(f, "scenario_file", spec.source_file);
        h5::writeAttr(f, "scenario", spec.resolved_yaml);
        h5::writeAttr(f, "seed", spec.seed);
        h5::writeAttr(f, "dt", spec.dt);
        h5::writeAttr(f, "ticks", result.ticks);
        h5::writeAttr(f, "end_reason", std::string(toString(result.end_reason)));
        h5::finish(f);
      },
      force ? Replace::allowed : Replace::never);
}

void writeSeriesPart(const std::string& path, const Scene& scene, const RunResult& result) {
  writeAtomically(path, [&](const std::string& tmp) {
    h5::Handle f = h5::createFile(tmp);
    writeRunGroup(f, result, true);
    writeScene(f, scene);
    h5::finish(f);
  });
}

std::optional<Scene> readSeriesScene(const std::string& file, const std::string& object) {
  const std::string name = object == "/" ? file : file + " at " + object;
  h5::Handle f, g;
  try {
    f = h5::openFile(file, false);
    g = h5::openGroup(f, object);
  } catch (const std::runtime_error& e) {
    throw ConfigError(name, 0, "", std::string("cannot be read (") + e.what() + ")");
  }
  return readRunScene(g, name);
}

RunFileInfo readRunFile(const std::string& path) {
  requireFileKind(path, "run");
  h5::Handle f = h5::openFile(path, false);
  const auto text = [&](const char* name) {
    return h5::hasAttr(f, name) ? h5::readStringAttr(f, name) : std::string();
  };
  RunFileInfo info;
  info.formsim_version = text("formsim_version");
  if (newerThanThisBuild(info.formsim_version))
    throw ConfigError(path, 0, "formsim_version",
                      "written by formsim " + info.formsim_version + ", newer than this build (" +
                          kVersion + "): read it with a newer formsim");
  info.git_revision = text("git_revision");
  info.scenario_name = text("scenario_name");
  info.scenario_file = text("scenario_file");
  info.scenario_yaml = text("scenario");
  info.end_reason = parseEndReason(text("end_reason"));
  if (h5::hasAttr(f, "ticks")) info.ticks = h5::readU64Attr(f, "ticks");
  if (h5::hasAttr(f, "dt")) info.dt = h5::readDoubleAttr(f, "dt");
  if (h5::hasAttr(f, "seed")) info.seed = h5::readU64Attr(f, "seed");
  info.scene = readRunScene(f, path);
  if (info.scene && info.seed && *info.seed != info.scene->seed)
    throw ConfigError(path, 0, "scene/seed", "disagrees with the root attribute seed");
  if (info.scene && h5::hasAttr(f, "dt") && info.dt != info.scene->dt)
    throw ConfigError(path, 0, "scene/dt", "disagrees with the root attribute dt");
  // The optional series each robot keeps, by their row counts (the data itself is not read).
  if (h5::exists(f, "/robots")) {
    h5::Handle robots = h5::openGroup(f, "robots");
    for (const std::string& robot : h5::children(robots)) {
      h5::Handle g = h5::openGroup(robots, robot);
      RunFileInfo::Recorded& rec = info.recorded[robot];
      const auto rows = [&](const char* name) -> std::optional<std::uint64_t> {
        if (!h5::exists(g, name)) return std::nullopt;
        const std::vector<std::uint64_t> shape = h5::shapeOf(g, name);
        return shape.empty() ? 1 : shape[0];
      };
      rec.scans = rows("scan_time");
      rec.particle_samples = rows("particle_time");
      rec.particles = rows("particle_weight");
      rec.contact_begins = rows("contact_time");
      rec.waiting = rows("waiting");
    }
  }
  if (!h5::exists(f, "/metrics")) return info;
  h5::Handle metrics = h5::openGroup(f, "metrics");
  for (const std::string& robot : h5::children(metrics)) {
    h5::Handle g = h5::openGroup(metrics, robot);
    for (const std::string& m : h5::children(g)) info.metrics[robot][m] = h5::readDoubles(g, m)[0];
  }
  return info;
}

void checkRunFile(const std::string& path) {
  readRunFile(path);
  h5::readEveryObject(path);
}

void checkSeriesPart(const std::string& path) {
  if (fs::is_directory(path)) throw ConfigError(path, 0, "", "is a directory, not a series part");
  if (!h5::isHdf5File(path)) throw ConfigError(path, 0, "", "not an HDF5 file");
  h5::readEveryObject(path);
  readRunScene(h5::openFile(path, false), path);
}

}  // namespace formsim
