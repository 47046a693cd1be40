// Controllers written in Python (formsim.Controller), in the loop: the bindings and the
// registry of the classes registered with formsim.register_controller.
#pragma once

#include <pybind11/pybind11.h>

#include "control/controller.hpp"

namespace formsim {

/// Adds formsim._core's controller bindings (Random, Observation, the registration calls) and
/// installs the handler that loads `.py` files named in `plugins:`.
void bindControllers(pybind11::module_& m);

/// Imports the `.py` plugin `file` (fresh each time) into `registry`: the script plugin handler
/// of control/plugin.hpp. Throws std::runtime_error naming the file, with Python's traceback,
/// when it does not import or registers nothing.
void loadPythonPlugin(const std::string& file, ControllerRegistry& registry);

/// Adds every Python controller registered outside a plugin file to `registry`.
void addPythonControllers(ControllerRegistry& registry);

}  // namespace formsim
