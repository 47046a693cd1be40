// The plugin entry points. A controller plugin is a shared library that defines both
// functions below with C linkage; formsim loads it (scenario key `plugins:`) and calls
// formsim_register_controllers with the same registry that holds the built-ins.
//
//   extern "C" int formsim_plugin_api_version() { return FORMSIM_PLUGIN_API_VERSION; }
//   extern "C" void formsim_register_controllers(formsim::ControllerRegistry* registry) {
//     registry->add(MyController::info());
//   }
#pragma once

#include "control/controller.hpp"

/// Bumped whenever Controller, ControllerInfo, ControllerContext, Observation or ControlOutput
/// change layout (2: ControllerContext carries the body limits; 3: Observation carries the
/// laser scan, ControllerInfo says reads_laser, ControllerContext carries a seed; 4: Controller
/// has listensTo(), ControllerContext carries tick_period and robot_exists; 5: Observation
/// carries the localizer's confidence).
#define FORMSIM_PLUGIN_API_VERSION 5

namespace formsim {

inline constexpr const char* kPluginVersionSymbol = "formsim_plugin_api_version";
inline constexpr const char* kPluginRegisterSymbol = "formsim_register_controllers";

/// Loads a plugin into `registry`. Throws std::runtime_error naming the library when it cannot
/// be opened, lacks an entry point, has another API version, or registers a taken type.
/// Libraries stay loaded for the life of the process (their code backs the controllers). A
/// plugin the registry has loaded already (the same name) is not loaded again.
/// A plugin named by a `.py` file goes to this handler instead of dlopen. The formsim Python
/// package installs one (it imports the file, which registers Python controllers); without one,
/// as in the formsim command, such a plugin is an error naming it. The handler throws
/// std::runtime_error naming the file when it cannot load it.
using ScriptPluginHandler = void (*)(const std::string& file, ControllerRegistry& registry);
void setScriptPluginHandler(ScriptPluginHandler handler);
/// True for a plugin that goes to the script handler (a `.py` file).
bool isScriptPlugin(const std::string& library);

void loadControllerPlugin(const std::string& library, ControllerRegistry& registry);

}  // namespace formsim
