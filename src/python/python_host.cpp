// libformsim_python_host.so: Python inside the formsim command, for the `.py` plugins a scenario
// names. The command loads this library only when it meets such a plugin (so that a run without
// one neither links nor starts Python), and this library starts the interpreter, imports the
// formsim package it was installed with (the folder above its own) and returns the package's
// table (python/embedding.hpp). The plugin's controllers then run as they do under
// formsim.Simulation: the same formsim._core code, which takes the GIL for each call.
#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "python/controllers.hpp"  // pybind11, and Python.h in the order it needs
#include "python/embedding.hpp"

namespace py = pybind11;

namespace {

// Where this library is: the formsim package folder, whose parent goes first on sys.path.
std::string packageRoot() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&formsim_python_start), &info) == 0 ||
      info.dli_fname == nullptr)
    return {};
  return std::filesystem::path(info.dli_fname).parent_path().parent_path().string();
}

// The interpreter as `python` would start it (its prefix, its site-packages, PYTHONPATH), but
// with no signal handlers of its own: Ctrl-C and SIGTERM stay the formsim command's.
bool startInterpreter(const char* python, std::string* error) {
  PyConfig config;
  PyConfig_InitPythonConfig(&config);
  config.install_signal_handlers = 0;
  config.parse_argv = 0;
  PyStatus status = PyConfig_SetBytesString(&config, &config.program_name, python);
  if (PyStatus_Exception(status) == 0) status = Py_InitializeFromConfig(&config);
  PyConfig_Clear(&config);
  if (PyStatus_Exception(status) != 0) {
    *error = std::string("cannot start Python: ") + (status.err_msg ? status.err_msg : "unknown");
    return false;
  }
  return true;
}

const formsim::PythonEmbedding* importPackage(std::string* error) {
  try {
    const std::string root = packageRoot();
    if (!root.empty()) py::module_::import("sys").attr("path").attr("insert")(0, root);
    py::module_::import("formsim");
    const auto* table = static_cast<const formsim::PythonEmbedding*>(
        PyCapsule_Import(formsim::kEmbeddingCapsule, 0));
    if (table == nullptr) throw py::error_already_set();
    if (table->version != formsim::kEmbeddingVersion) {
      *error = "the formsim package at " + root + " is of another build (embedding version " +
               std::to_string(table->version) + ", this command has " +
               std::to_string(formsim::kEmbeddingVersion) + ")";
      return nullptr;
    }
    return table;
  } catch (py::error_already_set& e) {
    *error = std::string("cannot import the formsim package: ") + e.what();
    return nullptr;
  }
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const formsim::PythonEmbedding*
formsim_python_start(const char* python, std::string* error) {
  static const formsim::PythonEmbedding* table = nullptr;
  static std::string failure;
  if (table != nullptr) return table;
  if (!failure.empty()) {
    *error = failure;
    return nullptr;
  }
  if (Py_IsInitialized() == 0 && !startInterpreter(python, &failure)) {
    *error = failure;
    return nullptr;
  }
  table = importPackage(&failure);
  if (table == nullptr) *error = failure;
  // From here on every call into Python takes the GIL itself (PyGILState / gil_scoped_acquire),
  // from whichever thread it runs on.
  PyEval_SaveThread();
  return table;
}
