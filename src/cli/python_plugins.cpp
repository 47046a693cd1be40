#include "cli/python_plugins.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "control/plugin.hpp"
#include "io/child_process.hpp"
#include "python/embedding.hpp"

namespace fs = std::filesystem;

namespace formsim::cli {
namespace {

// The host of the package this command was installed with, else of its build tree.
std::vector<std::string> hostCandidates() {
  std::vector<std::string> out;
#if defined(FORMSIM_PYTHON_HOST_INSTALLED) && defined(FORMSIM_PYTHON_HOST_BUILT)
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((self.parent_path() / FORMSIM_PYTHON_HOST_INSTALLED).lexically_normal());
  out.emplace_back(FORMSIM_PYTHON_HOST_BUILT);
#endif
  return out;
}

const PythonEmbedding* startPython(const std::string& plugin) {
  const std::vector<std::string> candidates = hostCandidates();
  if (candidates.empty())
    throw std::runtime_error("plugin " + plugin +
                             " is a Python file, and this formsim was built without its Python "
                             "package (scripts/setup.sh installs pybind11-dev and "
                             "python3-pybind11; then rebuild)");
  std::string host;
  for (const std::string& c : candidates) {
    std::error_code ec;
    if (fs::exists(c, ec)) {
      host = c;
      break;
    }
  }
  if (host.empty()) {
    std::string looked;
    for (const std::string& c : candidates) looked += (looked.empty() ? "" : ", ") + c;
    throw std::runtime_error("plugin " + plugin + " is a Python file, and formsim's Python host " +
                             "is not installed (looked for " + looked + ")");
  }
  // RTLD_GLOBAL: the extension modules Python loads next (formsim._core, numpy) find the
  // interpreter's symbols in the global scope, as in the python executable.
  void* handle = dlopen(host.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error("plugin " + plugin + ": cannot load formsim's Python host " + host +
                             ": " + (why ? why : "unknown"));
  }
  using StartFn = const PythonEmbedding* (*)(const char*, std::string*);
  auto start = reinterpret_cast<StartFn>(dlsym(handle, kPythonStartSymbol));
  if (start == nullptr)
    throw std::runtime_error("plugin " + plugin + ": " + host + " lacks " + kPythonStartSymbol);
  std::string error;
#ifdef FORMSIM_PYTHON_EXECUTABLE
  const PythonEmbedding* table = start(FORMSIM_PYTHON_EXECUTABLE, &error);
#else
  const PythonEmbedding* table = start("python3", &error);
#endif
  if (table == nullptr) throw std::runtime_error("plugin " + plugin + ": " + error);
  // Every child a sweep or a sandboxed read starts from here on forks an interpreter too.
  setForkHooks(table->fork_hooks);
  return table;
}

void loadThroughPython(const std::string& file, ControllerRegistry& registry) {
  static const PythonEmbedding* python = nullptr;
  if (python == nullptr) python = startPython(file);
  python->load_plugin(file, registry);
}

}  // namespace

void enablePythonPlugins() { setScriptPluginHandler(&loadThroughPython); }

}  // namespace formsim::cli
