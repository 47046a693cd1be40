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
/// laser scan, ControllerInfo says reads_laser, ControllerContext carries a seed).
#define FORMSIM_PLUGIN_API_VERSION 3

namespace formsim {

inline constexpr const char* kPluginVersionSymbol = "formsim_plugin_api_version";
inline constexpr const char* kPluginRegisterSymbol = "formsim_register_controllers";

/// Loads a plugin into `registry`. Throws std::runtime_error naming the library when it cannot
/// be opened, lacks an entry point, has another API version, or registers a taken type.
/// Libraries stay loaded for the life of the process (their code backs the controllers).
void loadControllerPlugin(const std::string& library, ControllerRegistry& registry);

}  // namespace formsim
