// formsim._core: the C++ side of `import formsim`. It holds a loaded scenario and its
// Simulation and hands Python the calls the CLI makes (loadScenario, Simulation, writeRunFile);
// nothing here simulates, loads or writes anything itself. formsim/__init__.py wraps it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/numeric_option.hpp"
#include "control/controller.hpp"
#include "core/config_error.hpp"
#include "io/run_file.hpp"
#include "io/version.hpp"
#include "python/controllers.hpp"
#include "python/embedding.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace py = pybind11;

namespace formsim {
namespace {

// How often a long step(n) takes the GIL back to look at Python's pending signals: Ctrl-C stops
// a run at a tick boundary within about this time, whatever a tick costs (4 us on the Eight,
// milliseconds with 1,000 robots). The clock is read every kClockTicks ticks (~20 ns a read).
constexpr std::chrono::milliseconds kSignalCheckEvery{20};
constexpr std::uint64_t kClockTicks = 8;

// A scenario loaded as `formsim run` loads it, and its simulation. The registry and the spec
// outlive the Simulation, which keeps references into both (the spec, the controllers' code).
class PySimulation {
 public:
  PySimulation(const std::string& path, std::optional<std::uint64_t> seed,
               std::vector<std::string> overrides)
      : registry_(builtinControllers()) {
    LoadOptions options;
    options.overrides = std::move(overrides);
    options.seed = seed;
    addPythonControllers(registry_);
    spec_ = loadScenario(path, options, registry_);
    sim_ = std::make_unique<Simulation>(spec_, registry_);
    for (const RobotSpec& r : spec_.robots) names_.push_back(r.name);
  }
  // A scenario given as text (a Python dict's YAML), named `name` in its errors.
  PySimulation(const ParsedScenario& parsed, std::optional<std::uint64_t> seed,
               std::vector<std::string> overrides)
      : registry_(builtinControllers()) {
    LoadOptions options;
    options.overrides = std::move(overrides);
    options.seed = seed;
    addPythonControllers(registry_);
    spec_ = loadScenario(parsed, options, registry_);
    sim_ = std::make_unique<Simulation>(spec_, registry_);
    for (const RobotSpec& r : spec_.robots) names_.push_back(r.name);
  }

  // Up to n ticks, fewer when the run ends first. A single tick keeps the GIL: a loop calling
  // step() once per tick is Python's anyway, and a release per call would only add to each
  // call's cost. Longer stretches let Python's other threads run, and stop at a tick boundary
  // for a pending signal (Ctrl-C).
  std::uint64_t step(std::uint64_t n) {
    idle();
    if (n == 1) {
      if (sim_->done()) return 0;
      sim_->step();
      return 1;
    }
    std::uint64_t done = 0;
    // Set and cleared with the GIL held, so every other call (which holds it) sees it.
    stepping_ = true;
    const struct Idle {
      bool& flag;
      ~Idle() { flag = false; }
    } idle_again{stepping_};
    while (done < n && !sim_->done()) {
      {
        const py::gil_scoped_release unlocked;
        const auto until = std::chrono::steady_clock::now() + kSignalCheckEvery;
        while (done < n && !sim_->done()) {
          sim_->step();
          ++done;
          if (done % kClockTicks == 0 && std::chrono::steady_clock::now() >= until) break;
        }
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return done;
  }

  std::uint64_t run() { return step(spec_.max_ticks); }

  py::array_t<double> pose(std::size_t i, Pose2 (Simulation::*get)(std::size_t) const) const {
    check(i);
    const Pose2 p = (sim_.get()->*get)(i);
    py::array_t<double> out(3);
    double* d = out.mutable_data();
    d[0] = p.x;
    d[1] = p.y;
    d[2] = p.theta;
    return out;
  }

  py::array_t<double> command(std::size_t i) const {
    check(i);
    const Twist t = sim_->command(i);
    py::array_t<double> out(2);
    out.mutable_data()[0] = t.v;
    out.mutable_data()[1] = t.omega;
    return out;
  }

  py::object scan(std::size_t i) const {
    check(i);
    const LaserScan* s = sim_->latestScan(i);
    if (s == nullptr) return py::none();
    py::array_t<double> out(static_cast<py::ssize_t>(s->ranges.size()));
    std::copy(s->ranges.begin(), s->ranges.end(), out.mutable_data());
    return out;
  }

  // Every robot's true pose in one array, filled here: no Python object per robot.
  py::array_t<double> poses() const {
    idle();
    const std::size_t n = sim_->robotCount();
    py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t{3}});
    double* d = out.mutable_data();
    for (std::size_t i = 0; i < n; ++i, d += 3) {
      const Pose2 p = sim_->truePose(i);
      d[0] = p.x;
      d[1] = p.y;
      d[2] = p.theta;
    }
    return out;
  }

  // Metrics alone: result() would copy every recorded series first.
  py::dict metrics() const {
    idle();
    py::dict out;
    for (std::size_t i = 0; i < names_.size(); ++i) {
      py::dict m;
      for (const auto& [k, v] : sim_->metrics(i)) m[py::str(k)] = v;
      out[py::str(names_[i])] = std::move(m);
    }
    return out;
  }

  std::uint64_t hash() const {
    idle();
    return sim_->result().hash();
  }

  // The run file `formsim run` writes, by the same writer, after the same early path check.
  void save(const std::string& path, bool force) const {
    idle();
    checkWritable(path, force);
    const RunResult result = sim_->result();
    const py::gil_scoped_release unlocked;
    writeRunFile(path, spec_, result, force);
  }

  std::uint64_t tick() const {
    idle();
    return sim_->tick();
  }
  double time() const { return static_cast<double>(tick()) * spec_.dt; }
  bool done() const {
    idle();
    return sim_->done();
  }
  const ScenarioSpec& spec() const { return spec_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  // While step(n) runs without the GIL, another Python thread must not read or step the state
  // it is changing.
  void idle() const {
    if (stepping_) throw std::runtime_error("the simulation is being stepped in another thread");
  }
  void check(std::size_t i) const {
    idle();
    if (i >= names_.size()) throw py::index_error("robot index out of range");
  }

  ControllerRegistry registry_;
  ScenarioSpec spec_;
  std::unique_ptr<Simulation> sim_;
  std::vector<std::string> names_;
  bool stepping_ = false;
};

// A C++ ConfigError becomes formsim.ConfigError (defined in Python, formsim/_errors.py) with
// the same file, line, key and message.
void translateConfigError(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ConfigError& e) {
    const py::object type = py::module_::import("formsim._errors").attr("ConfigError");
    const py::object error = type(e.what(), e.file(), e.line(), e.key(), e.message());
    PyErr_SetObject(type.ptr(), error.ptr());
  }
}

}  // namespace
}  // namespace formsim

namespace formsim {
void bindResults(py::module_& m);  // results.cpp
}

PYBIND11_MODULE(_core, m) {
  using formsim::PySimulation;
  using formsim::Simulation;
  m.doc() = "formsim's C++ core (internal; use the formsim package)";
  m.attr("version") = formsim::kVersion;
  m.attr("git_revision") = formsim::kGitRevision;
  // The range --seed takes (a seed must mean what the same `seed:` in a file means).
  m.attr("max_seed") = formsim::cli::kMaxSeed;
  py::register_exception_translator(&formsim::translateConfigError);
  formsim::bindResults(m);
  formsim::bindControllers(m);
  // For the formsim command's Python host (python/embedding.hpp).
  m.add_object("_embedding", py::capsule(&formsim::pythonEmbedding(), formsim::kEmbeddingCapsule));

  // Every method takes the object by reference: an instance whose __init__ failed or never ran
  // (Simulation.__new__) then raises a Python error instead of calling through a null pointer.
  using S = PySimulation;
  py::class_<S>(m, "Simulation")
      .def(py::init<const std::string&, std::optional<std::uint64_t>, std::vector<std::string>>(),
           py::arg("path"), py::arg("seed"), py::arg("overrides"))
      .def(py::init([](const std::string& text, const std::string& name,
                       std::optional<std::uint64_t> seed, std::vector<std::string> overrides) {
             return std::make_unique<S>(formsim::parseScenarioText(text, name), seed,
                                        std::move(overrides));
           }),
           py::arg("text"), py::arg("name"), py::arg("seed"), py::arg("overrides"))
      .def(
          "step", [](S& s, std::uint64_t n) { return s.step(n); }, py::arg("n") = 1,
          "Advances n ticks (default 1), fewer when the run ends first; returns how many.\n"
          "n > 1 runs inside C++ without the GIL; Ctrl-C stops at a tick boundary.")
      .def(
          "run", [](S& s) { return s.run(); },
          "Runs to the end (the duration, or every controller finished); returns the ticks taken.")
      .def_property_readonly(
          "tick", [](const S& s) { return s.tick(); }, "Ticks simulated so far.")
      .def_property_readonly(
          "time", [](const S& s) { return s.time(); },
          "Simulated time in seconds: tick * dt (the instant the state describes).")
      .def_property_readonly(
          "done", [](const S& s) { return s.done(); },
          "True once the duration is reached or every controller finished.")
      .def_property_readonly("names", [](const S& s) { return s.names(); })
      .def_property_readonly("name", [](const S& s) { return s.spec().name; })
      .def_property_readonly("seed", [](const S& s) { return s.spec().seed; })
      .def_property_readonly("dt", [](const S& s) { return s.spec().dt; })
      .def_property_readonly("max_ticks", [](const S& s) { return s.spec().max_ticks; })
      .def_property_readonly("scenario_yaml", [](const S& s) { return s.spec().resolved_yaml; })
      .def("truth", [](const S& s, std::size_t i) { return s.pose(i, &Simulation::truePose); })
      .def("estimate", [](const S& s, std::size_t i) { return s.pose(i, &Simulation::estimate); })
      .def("odometry", [](const S& s, std::size_t i) { return s.pose(i, &Simulation::odometry); })
      .def("command", [](const S& s, std::size_t i) { return s.command(i); })
      .def("scan", [](const S& s, std::size_t i) { return s.scan(i); })
      .def("poses", [](const S& s) { return s.poses(); })
      .def("metrics", [](const S& s) { return s.metrics(); })
      .def("hash", [](const S& s) { return s.hash(); })
      .def(
          "save", [](const S& s, const std::string& path, bool force) { s.save(path, force); },
          py::arg("path"), py::arg("force"));
}
