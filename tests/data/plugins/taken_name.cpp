// A plugin that tries to register a type that is already built in.
#include "control/giovanni_controller.hpp"
#include "control/plugin.hpp"

extern "C" int formsim_plugin_api_version() { return FORMSIM_PLUGIN_API_VERSION; }
extern "C" void formsim_register_controllers(formsim::ControllerRegistry* registry) {
  registry->add(formsim::GiovanniController::info());
}
