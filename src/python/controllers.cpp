// formsim.Controller in the loop. A Python controller class becomes a ControllerInfo whose
// controllers are PyController adapters: each holds one instance of the class and calls its
// command() at every control step, taking the GIL for that call alone (step(n) runs without
// it). Python's failures become C++ exceptions here, with the traceback, so that a failing
// controller fails the run with a message and never takes the process down.
#include "python/controllers.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/plugin.hpp"
#include "core/random.hpp"
#include "python/embedding.hpp"

namespace py = pybind11;

namespace formsim {
namespace {

/// A Python controller failed during a run (it raised, or returned a bad command): becomes
/// formsim.ControllerError.
class ControllerFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Python object a ControllerInfo or a controller can hold past the GIL: it is dropped with
// the GIL held, and leaked when the interpreter is already gone (a static destroyed at exit).
using PyRef = std::shared_ptr<py::object>;

PyRef hold(py::object o) {
  return PyRef(new py::object(std::move(o)), [](py::object* p) {
    if (Py_IsInitialized() == 0) return;
    const py::gil_scoped_acquire gil;
    delete p;
  });
}

// The Python traceback of the exception being handled, as the interpreter prints it.
std::string traceback(const py::error_already_set& e) {
  const py::object format = py::module_::import("traceback").attr("format_exception");
  std::string out;
  for (const py::handle line : format(e.type(), e.value(), e.trace()))
    out += line.cast<std::string>();
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// What Python sees at a control step: a copy of the observation (the inbox and scan live in
// the simulation only during the call).
struct PyObservation {
  std::uint64_t tick = 0;
  double time = 0.0;
  Pose2 pose;
  std::vector<Message> inbox;
  bool has_scan = false;
  LaserScan scan;
  bool has_confidence = false;
  PoseConfidence confidence;
};

// Classes registered outside a plugin file (added to every new Simulation's registry), and
// the registry a plugin file being imported registers into. Both are touched with the GIL.
std::vector<ControllerInfo>& registered() {
  static std::vector<ControllerInfo> list;
  return list;
}
ControllerRegistry* loading = nullptr;
std::size_t loaded_count = 0;
// Python controller calls in progress on this thread: a controller that steps a simulation from
// inside its own call would re-enter the simulation mid-tick. Per thread, since Python hands
// the GIL to another thread's controller (a run of `formsim regress -j 2`) in the middle of a
// call.
thread_local int calls_in_progress = 0;
struct InCall {
  InCall() { ++calls_in_progress; }
  ~InCall() { --calls_in_progress; }
  InCall(const InCall&) = delete;
  InCall& operator=(const InCall&) = delete;
};

class PyController final : public Controller {
 public:
  PyController(PyRef cls, std::string type, bool reads_laser)
      : cls_(std::move(cls)), type_(std::move(type)), reads_laser_(reads_laser) {}

  void configure(const ParamSet& params, const ControllerContext& context) override {
    const py::gil_scoped_acquire gil;
    robot_ = context.robot;
    py::dict values;
    for (const auto& [name, v] : params.values()) {
      switch (v.type) {
        case ParamType::kInteger:
          values[py::str(name)] = py::int_(static_cast<long>(v.number));
          break;
        case ParamType::kBool:
          values[py::str(name)] = py::bool_(v.flag);
          break;
        case ParamType::kString:
          values[py::str(name)] = py::str(v.text);
          break;
        case ParamType::kVector:
        case ParamType::kPoints:
          values[py::str(name)] = py::tuple(py::cast(v.vec));
          break;
        case ParamType::kNumber:
          values[py::str(name)] = py::float_(v.number);
          break;
      }
    }
    py::object path = py::none();
    if (context.path != nullptr) {
      py::list points;
      for (const Vec2& p : context.path->points()) points.append(py::make_tuple(p.x(), p.y()));
      path = py::tuple(points);
    }
    const py::object ctx = py::module_::import("types").attr("SimpleNamespace")(
        py::arg("robot") = context.robot, py::arg("leader") = context.leader,
        py::arg("period") = context.period, py::arg("path") = path,
        py::arg("max_speed") = context.limits.max_speed,
        py::arg("max_angular_speed") = context.limits.max_angular_speed,
        py::arg("seed") = context.seed);
    try {
      py::object self = (*cls_)();
      self.attr("_formsim_setup")(values, ctx);
      command_ = hold(self.attr("command"));
      outbox_ = hold(self.attr("_formsim_outbox"));
      goal_ = readGoal(self.attr("_formsim_goal")());
      self_ = hold(std::move(self));
    } catch (py::error_already_set& e) {
      // param_error(name, message): the file:line:key error a C++ controller raises.
      if (e.matches(py::module_::import("formsim._controller").attr("_ParamError"))) {
        const py::tuple args = e.value().attr("args");
        throw params.error(args[0].cast<std::string>(), args[1].cast<std::string>());
      }
      throw params.error(
          "type", "the Python controller '" + type_ + "' failed to configure:\n" + traceback(e));
    }
  }

  void reset(const Pose2& start) override {
    const py::gil_scoped_acquire gil;
    try {
      self_->attr("reset")(py::make_tuple(start.x, start.y, start.theta));
      readFinished();
    } catch (py::error_already_set& e) {
      throw ControllerFailure(where(0) + "reset() raised:\n" + traceback(e));
    }
  }

  void compute(const Observation& obs, ControlOutput& out) override {
    PyObservation o;
    o.tick = obs.tick;
    o.time = obs.time;
    o.pose = obs.pose;
    o.inbox.assign(obs.inbox.begin(), obs.inbox.end());
    if (reads_laser_ && obs.scan != nullptr) {
      o.has_scan = true;
      o.scan = *obs.scan;
    }
    if (obs.confidence != nullptr) {
      o.has_confidence = true;
      o.confidence = *obs.confidence;
    }
    double v = 0.0, omega = 0.0;
    {
      const py::gil_scoped_acquire gil;
      if (calls_in_progress > 0)
        throw ControllerFailure(where(obs.tick) +
                                "was called from inside a Python controller's call: a "
                                "controller must not step a simulation");
      const InCall in_call;
      try {
        const py::object r = (*command_)(py::cast(std::move(o)));
        if (!py::isinstance<py::tuple>(r) && !py::isinstance<py::list>(r))
          throw ControllerFailure(where(obs.tick) + "command() returned " +
                                  py::repr(r).cast<std::string>() + ", not (v, omega)");
        const py::sequence seq = r;
        if (seq.size() != 2)
          throw ControllerFailure(where(obs.tick) + "command() returned " +
                                  py::repr(r).cast<std::string>() + ", not (v, omega)");
        v = seq[0].cast<double>();
        omega = seq[1].cast<double>();
        readFinished();
        takeOutbox(obs.tick, out);
      } catch (py::error_already_set& e) {
        // Ctrl-C (KeyboardInterrupt, raised by Python's handler inside the call) and
        // SystemExit stay what they are: the user stopped the run, the controller did not fail.
        if (!e.matches(PyExc_Exception)) throw;
        throw ControllerFailure(where(obs.tick) + "command() raised:\n" + traceback(e));
      } catch (const py::cast_error&) {
        throw ControllerFailure(where(obs.tick) + "command() must return two numbers (v, omega)");
      }
    }
    if (!std::isfinite(v) || !std::isfinite(omega))
      throw ControllerFailure(where(obs.tick) +
                              "command() returned a command that is not finite: (v, omega) = (" +
                              formatNumber(v) + ", " + formatNumber(omega) + ")");
    out.cmd = {v, omega};
  }

  std::optional<FormationGoal> formationGoal() const override { return goal_; }

  // Read after each call into Python: the simulation asks every tick, and the state it
  // depends on changes only inside those calls.
  bool finished() const override { return finished_; }

 private:
  std::string where(std::uint64_t tick) const {
    return "robot '" + robot_ + "', tick " + std::to_string(tick) + ": the Python controller '" +
           type_ + "' ";
  }

  // formation_goal()'s {"along_track": d} or {"offset": (x, y)}, with an optional "band"
  // (checked by formsim/_controller.py), as a C++ follower's FormationGoal.
  static std::optional<FormationGoal> readGoal(const py::object& g) {
    if (g.is_none()) return std::nullopt;
    const py::dict d = g;
    FormationGoal goal;
    if (d.contains("band")) goal.band = d["band"].cast<double>();
    if (d.contains("offset")) {
      const auto xy = d["offset"].cast<std::pair<double, double>>();
      goal.kind = FormationGoal::Kind::kOffset;
      goal.offset = Vec2(xy.first, xy.second);
      goal.d_target = goal.offset.norm();
    } else {
      goal.d_target = d["along_track"].cast<double>();
    }
    return goal;
  }

  // The messages send() queued in this call, as the C++ controller's outbox.
  void takeOutbox(std::uint64_t tick, ControlOutput& out) {
    const py::list queued = py::reinterpret_borrow<py::list>(*outbox_);
    if (queued.empty()) return;
    for (const py::handle item : queued) {
      const py::tuple t = py::reinterpret_borrow<py::tuple>(item);
      Message m;
      m.topic = t[0].cast<std::string>();
      for (const py::handle x : py::reinterpret_borrow<py::tuple>(t[1])) {
        if (m.data.size() == MessageData::kMaxValues)
          throw ControllerFailure(where(tick) + "sent a message of more than " +
                                  std::to_string(MessageData::kMaxValues) + " values");
        m.data.push_back(x.cast<double>());
      }
      out.outbox.push_back(std::move(m));
    }
    queued.attr("clear")();
  }

  // `finished` is an attribute or a property; a method is called.
  void readFinished() {
    py::object f = self_->attr("finished");
    if (PyCallable_Check(f.ptr()) != 0) f = f();
    finished_ = f.cast<bool>();
  }

  PyRef cls_;
  std::string type_;
  bool reads_laser_ = false;
  std::string robot_;
  PyRef self_;
  PyRef command_;
  PyRef outbox_;
  std::optional<FormationGoal> goal_;
  bool finished_ = false;
};

ParamSpec paramSpec(const py::tuple& d) {
  // (kind, name, default, unit, lo, hi, description, choices), checked by formsim.params.
  const auto kind = d[0].cast<std::string>();
  const auto name = d[1].cast<std::string>();
  const auto unit = d[3].cast<std::string>();
  const auto desc = d[6].cast<std::string>();
  if (kind == "number") {
    return ParamSpec::number(name, d[2].cast<double>(), unit, desc, d[4].cast<double>(),
                             d[5].cast<double>());
  }
  if (kind == "integer") {
    ParamSpec s =
        ParamSpec::integer(name, d[2].cast<long>(), desc, d[4].cast<double>(), d[5].cast<double>());
    s.unit = unit;
    return s;
  }
  if (kind == "bool") return ParamSpec::boolean(name, d[2].cast<bool>(), desc);
  if (kind == "choice")
    return ParamSpec::choice(name, d[2].cast<std::string>(), d[7].cast<std::vector<std::string>>(),
                             desc);
  throw std::invalid_argument("unknown parameter kind " + kind);
}

void registerController(const std::string& type, const py::object& cls,
                        const std::string& description, const std::vector<py::tuple>& params,
                        bool needs_path, bool needs_leader, bool reads_laser) {
  if (builtinControllers().find(type) != nullptr)
    throw std::invalid_argument("controller type '" + type + "' is a built-in controller's");
  ControllerInfo info;
  info.type = type;
  info.description = description;
  for (const py::tuple& p : params) info.params.push_back(paramSpec(p));
  info.needs_path = needs_path;
  info.needs_leader = needs_leader;
  info.reads_laser = reads_laser;
  const PyRef held = hold(cls);
  info.create = [held, type, reads_laser] {
    return std::make_unique<PyController>(held, type, reads_laser);
  };
  if (loading != nullptr) {
    loading->add(std::move(info));  // a type taken in this registry: std::invalid_argument
    ++loaded_count;
    return;
  }
  // Outside a plugin file a class registered again replaces the former (a notebook's cell
  // run twice).
  for (ControllerInfo& i : registered()) {
    if (i.type == type) {
      i = std::move(info);
      return;
    }
  }
  registered().push_back(std::move(info));
}

void translateControllerFailure(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ControllerFailure& e) {
    const py::object type = py::module_::import("formsim._controller").attr("ControllerError");
    PyErr_SetString(type.ptr(), e.what());
  }
}

}  // namespace

void loadPythonPlugin(const std::string& file, ControllerRegistry& registry) {
  const py::gil_scoped_acquire gil;
  ControllerRegistry* const outer = loading;
  const std::size_t outer_count = loaded_count;
  loading = &registry;
  loaded_count = 0;
  const struct Restore {
    ControllerRegistry* r;
    std::size_t n;
    ~Restore() {
      loading = r;
      loaded_count = n;
    }
  } restore{outer, outer_count};
  try {
    py::module_::import("formsim._controller").attr("_load_plugin")(file);
  } catch (py::error_already_set& e) {
    throw std::runtime_error("Python plugin " + file + " failed to import:\n" + traceback(e));
  }
  if (loaded_count == 0)
    throw std::runtime_error("Python plugin " + file +
                             " registered no controller (it must call "
                             "formsim.register_controller)");
}

void addPythonControllers(ControllerRegistry& registry) {
  for (const ControllerInfo& i : registered())
    if (registry.find(i.type) == nullptr) registry.add(i);
}

void bindControllers(py::module_& m) {
  setScriptPluginHandler(&loadPythonPlugin);
  setForkHooks(pythonEmbedding().fork_hooks);
  py::register_exception_translator(&translateControllerFailure);
  // Drop the registered classes while the interpreter still runs.
  py::module_::import("atexit").attr("register")(py::cpp_function([] { registered().clear(); }));

  py::class_<RandomStream>(m, "Random",
                           "A seeded random stream (xoshiro256**), the generator C++ components "
                           "use; a controller's self.random is seeded with its ctx.seed.")
      .def(py::init<std::uint64_t>(), py::arg("seed"))
      .def(
          "uniform", [](RandomStream& r, double lo, double hi) { return r.uniform(lo, hi); },
          py::arg("lo") = 0.0, py::arg("hi") = 1.0, "Uniform in [lo, hi) (default [0, 1)).")
      .def(
          "normal", [](RandomStream& r, double mean, double std) { return r.normal(mean, std); },
          py::arg("mean") = 0.0, py::arg("std") = 1.0, "Normal with mean and standard deviation.")
      .def(
          "below",
          [](RandomStream& r, std::uint64_t n) {
            if (n == 0) throw py::value_error("below(n) needs n > 0");
            return r.below(n);
          },
          py::arg("n"), "A uniform integer in [0, n).");

  py::class_<Message>(m, "Message", "A message received from another robot.")
      .def_readonly("topic", &Message::topic)
      .def_readonly("sender", &Message::from)
      .def_readonly("sent_tick", &Message::sent_tick)
      .def_readonly("seq", &Message::seq)
      .def_property_readonly("data", [](const Message& msg) {
        py::tuple t(msg.data.size());
        for (std::size_t i = 0; i < msg.data.size(); ++i) t[i] = msg.data[i];
        return t;
      });

  py::class_<PyObservation>(m, "Observation", "What a controller sees at a control step.")
      .def_readonly("tick", &PyObservation::tick)
      .def_readonly("time", &PyObservation::time)
      .def_property_readonly("x", [](const PyObservation& o) { return o.pose.x; })
      .def_property_readonly("y", [](const PyObservation& o) { return o.pose.y; })
      .def_property_readonly("theta", [](const PyObservation& o) { return o.pose.theta; })
      .def_property_readonly(
          "pose",
          [](const PyObservation& o) { return py::make_tuple(o.pose.x, o.pose.y, o.pose.theta); },
          "The robot's pose estimate (x, y, theta), as its localization gives it.")
      .def_readonly("inbox", &PyObservation::inbox)
      .def_property_readonly(
          "scan",
          [](const PyObservation& o) -> py::object {
            if (!o.has_scan) return py::none();
            py::array_t<double> a(static_cast<py::ssize_t>(o.scan.ranges.size()));
            std::copy(o.scan.ranges.begin(), o.scan.ranges.end(), a.mutable_data());
            return a;
          },
          "This tick's laser ranges (numpy), or None.")
      .def_property_readonly("scan_angle_min",
                             [](const PyObservation& o) { return o.scan.angle_min; })
      .def_property_readonly("scan_angle_increment",
                             [](const PyObservation& o) { return o.scan.angle_increment; })
      .def_property_readonly("scan_range_max",
                             [](const PyObservation& o) { return o.scan.range_max; })
      .def_property_readonly(
          "confidence",
          [](const PyObservation& o) -> py::object {
            if (!o.has_confidence) return py::none();
            const PoseConfidence& c = o.confidence;
            py::array_t<double> cov({3, 3});
            for (int r = 0; r < 3; ++r)
              for (int k = 0; k < 3; ++k) cov.mutable_at(r, k) = c.covariance(r, k);
            py::dict d;
            d["covariance"] = cov;
            d["best_weight"] = c.best_weight;
            d["clusters"] = c.clusters;
            d["fit"] = c.fit;
            d["recovery"] = c.recovery;
            d["localized"] = c.localized;
            d["updates"] = c.updates;
            return d;
          },
          "AMCL's confidence as of its last update (dict: covariance 3x3 of x, y, theta, "
          "best_weight, clusters, fit, recovery, localized, updates), or None without AMCL.");

  m.def("register_controller", &registerController, py::arg("type"), py::arg("cls"),
        py::arg("description"), py::arg("params"), py::arg("needs_path"), py::arg("needs_leader"),
        py::arg("reads_laser"));
  m.def("stream_seed",
        [](std::uint64_t run_seed, const std::string& owner, const std::string& component) {
          return streamSeed(run_seed, owner, component);
        });
}

}  // namespace formsim
