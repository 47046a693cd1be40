#include <dlfcn.h>

#include <stdexcept>

#include "control/plugin.hpp"

namespace formsim {
namespace {

ScriptPluginHandler script_handler = nullptr;

}  // namespace

bool isScriptPlugin(const std::string& library) {
  return library.size() > 3 && library.compare(library.size() - 3, 3, ".py") == 0;
}

void setScriptPluginHandler(ScriptPluginHandler handler) { script_handler = handler; }

void loadControllerPlugin(const std::string& library, ControllerRegistry& registry) {
  if (registry.hasPlugin(library)) return;
  if (isScriptPlugin(library)) {
    if (script_handler == nullptr)
      throw std::runtime_error("plugin " + library +
                               " is a Python file, and this program has no Python to load it "
                               "with");
    // As below: a failing plugin leaves the registry unchanged.
    ControllerRegistry scratch = registry;
    script_handler(library, scratch);
    scratch.addPlugin(library);
    registry = std::move(scratch);
    return;
  }
  // RTLD_NOW: an unresolved symbol is reported here, not as a crash mid-run.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error("cannot load plugin " + library + ": " + (why ? why : "unknown"));
  }
  using VersionFn = int (*)();
  using RegisterFn = void (*)(ControllerRegistry*);
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, kPluginVersionSymbol));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, kPluginRegisterSymbol));
  if (version == nullptr || reg == nullptr)
    throw std::runtime_error("plugin " + library + " lacks the entry point '" +
                             (version == nullptr ? kPluginVersionSymbol : kPluginRegisterSymbol) +
                             "'");
  if (version() != FORMSIM_PLUGIN_API_VERSION)
    throw std::runtime_error("plugin " + library + " was built for plugin API " +
                             std::to_string(version()) + ", this formsim has " +
                             std::to_string(FORMSIM_PLUGIN_API_VERSION));
  // Register into a scratch copy first so a failing plugin leaves the registry unchanged.
  ControllerRegistry scratch = registry;
  try {
    reg(&scratch);
  } catch (const std::exception& e) {
    throw std::runtime_error("plugin " + library + ": " + e.what());
  }
  scratch.addPlugin(library);
  registry = std::move(scratch);
}

}  // namespace formsim
