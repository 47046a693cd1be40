// formsim._core's readers of results: run and sweep files read by the C++ readers `formsim
// info` and `formsim export` use (io/run_file.hpp, io/sweep_file.hpp, io/scene_file.hpp), after
// the same check of the whole file in a child process (io/sandboxed_read.hpp), and `formsim
// sweep`'s runSweep. Python (formsim/_results.py) only arranges what these return.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "batch/sweep.hpp"
#include "core/config_error.hpp"
#include "io/file_kind.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "io/sandboxed_read.hpp"
#include "io/scene_file.hpp"
#include "io/sweep_file.hpp"

namespace py = pybind11;

namespace formsim {
namespace {

// A problem with a file becomes formsim.FileError (formsim/_results.py, a ConfigError) with
// the C++ error's file, line and key; an HDF5 failure below the readers names the file.
[[noreturn]] void raiseFileError(const std::string& file, int line, const std::string& key,
                                 const std::string& message, const std::string& text) {
  const py::object type = py::module_::import("formsim._results").attr("FileError");
  const py::object error = type(text, file, line, key, message);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

template <class F>
auto fileErrors(const std::string& path, F&& read) {
  try {
    return read();
  } catch (const ConfigError& e) {
    raiseFileError(e.file().empty() ? path : e.file(), e.line(), e.key(), e.message(), e.what());
  } catch (const std::runtime_error& e) {
    const std::string message = std::string("not a readable formsim file (") + e.what() + ")";
    raiseFileError(path, 0, "", message, path + ": " + message);
  }
}

// What the child reads of an untrusted file: the run reader's or the sweep reader's whole read,
// and then every object, as `formsim info` does (with a sweep's series: open offers them).
void checkResultsFile(const std::string& path) {
  const std::string kind = fileKind(path);
  if (kind == "run")
    checkRunFile(path);
  else if (kind == "sweep")
    checkSweepFile(path, true);
  else
    throw ConfigError(path, 0, "", "unknown formsim file kind '" + kind + "'");
}

py::object paramValue(const ParamValue& v) {
  switch (v.type) {
    case ParamType::kNumber:
      return py::float_(v.number);
    case ParamType::kInteger:
      return py::int_(static_cast<long long>(v.number));
    case ParamType::kBool:
      return py::bool_(v.flag);
    case ParamType::kString:
      return py::str(v.text);
    case ParamType::kVector:
      return py::array_t<double>(static_cast<py::ssize_t>(v.vec.size()), v.vec.data());
    case ParamType::kPoints:
      return py::array_t<double>({static_cast<py::ssize_t>(v.vec.size() / 2), py::ssize_t{2}},
                                 v.vec.data());
  }
  return py::none();
}

py::dict paramDict(const ParamSet& set) {
  py::dict out;
  for (const auto& [name, v] : set.values()) out[py::str(name)] = paramValue(v);
  return out;
}

template <class T>
py::dict structDict(const T& t) {
  return paramDict(T::schema().params(t));
}

py::array_t<double> poseArray(const Pose2& p) {
  const double v[3] = {p.x, p.y, p.theta};
  return py::array_t<double>(3, v);
}

py::dict robotDict(const RobotSpec& r) {
  py::dict d;
  d["name"] = r.name;
  d["start"] = poseArray(r.start);
  d["body"] = structDict(r.body);
  d["encoders"] = structDict(r.encoders);
  d["localization"] = std::string(toString(r.localization));
  d["controller"] = r.controller_type;
  d["controller_params"] = paramDict(r.controller_params);
  d["control_every"] = r.control_every;
  d["leader"] = r.leader;
  d["laser"] = r.laser ? py::object(structDict(*r.laser)) : py::none();
  d["record_scans"] = r.record_scans;
  d["localization_gate"] = r.gate ? py::object(structDict(*r.gate)) : py::none();
  if (r.amcl) {
    py::dict a = structDict(r.amcl->params);
    a["initial_pose"] = poseArray(r.amcl->initial_pose);
    a["global_localization"] = r.amcl->global_localization;
    a["record_particles_every"] = r.amcl->record_particles_every;
    d["amcl"] = std::move(a);
  } else {
    d["amcl"] = py::none();
  }
  return d;
}

py::dict worldDict(const WorldSpec& w) {
  py::dict d;
  py::array_t<double> boxes({static_cast<py::ssize_t>(w.boxes.size()), py::ssize_t{5}});
  double* b = boxes.mutable_data();
  for (const WorldSpec::Box& box : w.boxes) {
    *b++ = box.center.x();
    *b++ = box.center.y();
    *b++ = box.size.x();
    *b++ = box.size.y();
    *b++ = box.angle;
  }
  d["boxes"] = std::move(boxes);
  py::list walls;
  for (const WorldSpec::Wall& wall : w.walls) {
    py::array_t<double> pts({static_cast<py::ssize_t>(wall.points.size()), py::ssize_t{2}});
    double* p = pts.mutable_data();
    for (const Vec2& v : wall.points) {
      *p++ = v.x();
      *p++ = v.y();
    }
    py::dict wd;
    wd["points"] = std::move(pts);
    wd["closed"] = wall.closed;
    walls.append(std::move(wd));
  }
  d["walls"] = std::move(walls);
  d["robot_collisions"] = w.robot_collisions;
  d["step_every_body"] = w.step_every_body;
  d["velocity_iterations"] = w.solver.velocity_iterations;
  d["position_iterations"] = w.solver.position_iterations;
  d["continuous"] = w.solver.continuous;
  d["map_file"] = w.map_file;
  if (w.map) {
    const OccupancyMap& m = *w.map;
    py::dict md;
    md["resolution"] = m.resolution;
    md["origin"] = poseArray(m.origin);
    // Row y, column x, as the grid's index y * width + x.
    md["cells"] = py::array_t<std::int8_t>(
        {static_cast<py::ssize_t>(m.height), static_cast<py::ssize_t>(m.width)}, m.cells.data());
    d["map"] = std::move(md);
  } else {
    d["map"] = py::none();
  }
  return d;
}

py::dict sceneDict(const Scene& s) {
  py::dict d;
  d["formsim_version"] = s.formsim_version;
  d["name"] = s.name;
  d["seed"] = s.seed;
  d["dt"] = s.dt;
  d["max_ticks"] = s.max_ticks;
  d["record_every"] = s.record_every;
  d["record_events"] = s.record_events;
  d["steady_after"] = s.steady_after;
  py::dict robots;
  for (const RobotSpec& r : s.robots) robots[py::str(r.name)] = robotDict(r);
  d["robots"] = std::move(robots);
  d["world"] = worldDict(s.world);
  d["network"] = structDict(s.network);
  py::list links;
  for (const ScenarioSpec::LinkOverride& l : s.links) {
    py::dict ld = structDict(l.params);
    ld["from"] = l.from;
    ld["to"] = l.to;
    links.append(std::move(ld));
  }
  d["links"] = std::move(links);
  d["plugins"] = s.plugins;
  return d;
}

// Checks `path` in a child, then returns its kind ("run" or "sweep").
std::string checkedKind(const std::string& path) {
  return fileErrors(path, [&] {
    {
      const py::gil_scoped_release unlocked;
      readInChild({path}, "run or sweep", checkResultsFile);
    }
    return fileKind(path);
  });
}

py::dict readRun(const std::string& path) {
  return fileErrors(path, [&] {
    const RunFileInfo info = readRunFile(path);
    py::dict d;
    d["formsim_version"] = info.formsim_version;
    d["git_revision"] = info.git_revision;
    d["scenario_name"] = info.scenario_name;
    d["scenario_file"] = info.scenario_file;
    d["scenario"] = info.scenario_yaml;
    d["end_reason"] =
        info.end_reason ? py::object(py::str(std::string(toString(*info.end_reason)))) : py::none();
    d["seed"] = info.seed ? py::object(py::int_(*info.seed)) : py::none();
    d["ticks"] = info.ticks;
    d["dt"] = info.dt;
    d["scene"] = info.scene ? py::object(sceneDict(*info.scene)) : py::none();
    py::dict metrics;
    for (const auto& [robot, m] : info.metrics) metrics[py::str(robot)] = m;
    d["metrics"] = std::move(metrics);
    return d;
  });
}

h5::Handle runRoot(const h5::Handle& file, const std::string& object) {
  return object == "/" ? h5::openGroup(file, "/") : h5::openGroup(file, object);
}

// robot -> the datasets it recorded, under the run group `object` of `path`.
py::dict seriesNames(const std::string& path, const std::string& object) {
  return fileErrors(path, [&] {
    const h5::Handle f = h5::openFile(path, false);
    const h5::Handle root = runRoot(f, object);
    py::dict out;
    const h5::Handle robots = h5::openGroup(root, "robots");
    for (const std::string& r : h5::children(robots))
      out[py::str(r)] = h5::children(h5::openGroup(robots, r));
    return out;
  });
}

// The attributes of each /robots/<robot> group of the run group `object` (docs/hdf5_layout.md):
// the strings as str, the numbers (m, s) as float, each only where the file has it.
py::dict robotAttrs(const std::string& path, const std::string& object) {
  return fileErrors(path, [&] {
    const h5::Handle f = h5::openFile(path, false);
    const h5::Handle robots = h5::openGroup(runRoot(f, object), "robots");
    py::dict out;
    for (const std::string& r : h5::children(robots)) {
      const h5::Handle g = h5::openGroup(robots, r);
      py::dict d;
      for (const char* a : {"controller", "localization", "leader", "formation_kind"})
        if (h5::hasAttr(g, a)) d[a] = h5::readStringAttr(g, a);
      for (const char* a : {"d_target", "band", "offset_x", "offset_y", "finish_time"})
        if (h5::hasAttr(g, a)) d[a] = h5::readDoubleAttr(g, a);
      out[py::str(r)] = std::move(d);
    }
    return out;
  });
}

template <class T>
py::array_t<T> shaped(const std::vector<T>& v, const std::vector<std::uint64_t>& shape) {
  std::vector<py::ssize_t> dims(shape.begin(), shape.end());
  if (dims.empty()) dims.push_back(static_cast<py::ssize_t>(v.size()));
  return py::array_t<T>(dims, v.data());
}

// One dataset of the run group `object`: `name` under /robots/<robot>, or at the run's root
// when `robot` is empty (`time`). The file's element type: doubles, u64 offsets, u8 flags, and
// float32 particles (read as doubles by the reader and narrowed back, which is exact).
py::array readSeries(const std::string& path, const std::string& object, const std::string& robot,
                     const std::string& name) {
  return fileErrors(path, [&]() -> py::array {
    const h5::Handle f = h5::openFile(path, false);
    const h5::Handle root = runRoot(f, object);
    const h5::Handle g =
        robot.empty() ? runRoot(f, object) : h5::openGroup(root, "robots/" + robot);
    if (!h5::exists(g, name)) {
      const std::string where = robot.empty() ? name : "robots/" + robot + "/" + name;
      throw ConfigError(path, 0, where, "no such series in " + object);
    }
    const std::vector<std::uint64_t> shape = h5::shapeOf(g, name);
    if (name == "particle_offset") return shaped(h5::readU64(g, name), shape);
    if (name == "waiting") return shaped(h5::readU8(g, name), shape);
    const std::vector<double> v = h5::readDoubles(g, name);
    if (name == "particle_pose" || name == "particle_weight")
      return shaped(std::vector<float>(v.begin(), v.end()), shape);
    return shaped(v, shape);
  });
}

// /runs as columns, in export order (columnNames): numpy arrays for numbers, lists of str for
// text; and the sweep's root attributes.
py::dict readRuns(const std::string& path) {
  return fileErrors(path, [&] {
    const SweepTable t = readSweepFile(path);
    const std::size_t n = t.rows.size();
    py::array_t<std::uint64_t> index(static_cast<py::ssize_t>(n)),
        seed(static_cast<py::ssize_t>(n)), ticks(static_cast<py::ssize_t>(n));
    py::array_t<double> wall(static_cast<py::ssize_t>(n));
    py::list status, cause, message;
    for (std::size_t i = 0; i < n; ++i) {
      const RunRow& r = t.rows[i];
      index.mutable_data()[i] = r.index;
      seed.mutable_data()[i] = r.seed;
      wall.mutable_data()[i] = r.wall_time;
      ticks.mutable_data()[i] = r.ticks;
      status.append(py::str(std::string(toString(r.status))));
      cause.append(py::str(std::string(toString(r.cause()))));
      message.append(py::str(r.message));
    }
    py::list params;
    for (std::size_t k = 0; k < t.param_keys.size(); ++k) {
      py::object col;
      if (t.param_numeric[k]) {
        py::array_t<double> a(static_cast<py::ssize_t>(n));
        for (std::size_t i = 0; i < n; ++i) a.mutable_data()[i] = t.rows[i].params[k].number;
        col = std::move(a);
      } else {
        py::list l;
        for (std::size_t i = 0; i < n; ++i) l.append(py::str(t.rows[i].params[k].text));
        col = std::move(l);
      }
      params.append(py::make_tuple(t.param_keys[k], col));
    }
    // Metric columns: the union over rows in name order, NaN where a row lacks one (as the
    // writer stores them).
    std::map<std::string, std::vector<double>> metric_cols;
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& [name, v] : t.rows[i].metrics) {
        auto [it, fresh] = metric_cols.try_emplace(name);
        if (fresh) it->second.assign(n, std::numeric_limits<double>::quiet_NaN());
        it->second[i] = v;
      }
    py::list metrics;
    for (const auto& [name, v] : metric_cols)
      metrics.append(
          py::make_tuple(name, py::array_t<double>(static_cast<py::ssize_t>(n), v.data())));
    py::dict attrs;
    attrs["formsim_version"] = t.attrs.formsim_version;
    attrs["git_revision"] = t.attrs.git_revision;
    attrs["experiment"] = t.attrs.experiment;
    attrs["experiment_hash"] = t.attrs.experiment_hash;
    attrs["experiment_file"] = t.attrs.experiment_file;
    attrs["base_scenario"] = t.attrs.base_scenario;
    attrs["run_count"] = t.attrs.run_count;
    attrs["shard"] = t.attrs.shard;
    std::vector<std::uint64_t> with_series;
    for (const auto& [i, ref] : t.series) with_series.push_back(i);
    py::dict d;
    d["attrs"] = std::move(attrs);
    d["index"] = std::move(index);
    d["seed"] = std::move(seed);
    d["params"] = std::move(params);
    d["metrics"] = std::move(metrics);
    d["status"] = std::move(status);
    d["cause"] = std::move(cause);
    d["message"] = std::move(message);
    d["wall_time"] = std::move(wall);
    d["ticks"] = std::move(ticks);
    d["series"] = std::move(with_series);
    return d;
  });
}

// The scene of the run group `object` (a sweep's /series/<index>), checked against its robots.
py::object readSweepScene(const std::string& path, const std::string& object) {
  return fileErrors(path, [&]() -> py::object {
    const std::optional<Scene> s = readSeriesScene(path, object);
    return s ? py::object(sceneDict(*s)) : py::none();
  });
}

// How often formsim.sweep looks at Python's pending signals (Ctrl-C) while the sweep runs.
constexpr std::chrono::milliseconds kSweepPoll{20};

// `formsim sweep` itself. The GIL is released while the pool runs; the progress line goes to
// stderr as the CLI's does.
py::dict sweep(const std::string& experiment, const std::string& output, std::size_t jobs,
               bool series, bool resume, bool force, bool quiet, std::optional<std::size_t> seeds,
               std::vector<std::string> sets) {
  SweepOptions o;
  o.experiment_file = experiment;
  o.output = output;
  o.jobs = jobs;
  o.series = series;
  o.resume = resume;
  o.force = force;
  o.progress = !quiet;
  o.experiment.seeds = seeds;
  o.experiment.sets = std::move(sets);
  // The sweep runs on a thread of its own while this one, Python's, looks at pending signals:
  // Ctrl-C sets `stop`, which ends the sweep as SIGINT ends `formsim sweep` (the runs done are
  // written, the rest left to resume=True), and its KeyboardInterrupt is raised once the file
  // is written. The sweep's thread never touches Python.
  std::atomic<bool> stop{false};
  std::atomic<bool> finished{false};
  o.stop = &stop;
  SweepSummary s;
  std::exception_ptr failure;
  std::optional<py::error_already_set> interrupt;
  std::thread runner([&] {
    try {
      s = runSweep(o);
    } catch (...) {
      failure = std::current_exception();
    }
    finished = true;
  });
  while (!finished) {
    {
      const py::gil_scoped_release unlocked;
      std::this_thread::sleep_for(kSweepPoll);
    }
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();  // takes the pending exception (KeyboardInterrupt) off Python
      stop = true;
    }
  }
  {
    const py::gil_scoped_release unlocked;
    runner.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (interrupt) throw std::move(*interrupt);
  py::dict d;
  d["total"] = s.total;
  d["done"] = s.done;
  d["resumed"] = s.resumed;
  d["ok"] = s.ok;
  d["broken"] = s.broken;
  d["failed"] = s.failed;
  d["runs_per_second"] = s.runs_per_second;
  d["interrupted"] = s.interrupted;
  return d;
}

}  // namespace

void bindResults(py::module_& m) {
  m.def("checked_kind", &checkedKind, py::arg("path"),
        "Reads the whole file in a child process (as `formsim info` does), then its kind.");
  m.def("read_run", &readRun, py::arg("path"));
  m.def("series_names", &seriesNames, py::arg("path"), py::arg("object"));
  m.def("robot_attrs", &robotAttrs, py::arg("path"), py::arg("object"));
  m.def("read_series", &readSeries, py::arg("path"), py::arg("object"), py::arg("robot"),
        py::arg("name"));
  m.def("read_runs", &readRuns, py::arg("path"));
  m.def("read_sweep_scene", &readSweepScene, py::arg("path"), py::arg("object"));
  m.def("sweep", &sweep, py::arg("experiment"), py::arg("output"), py::arg("jobs"),
        py::arg("series"), py::arg("resume"), py::arg("force"), py::arg("quiet"), py::arg("seeds"),
        py::arg("sets"));
}

}  // namespace formsim
