// `.py` plugins in the formsim command: the script plugin handler (control/plugin.hpp) that
// loads the Python package's host library the first time a scenario names one, and from then
// on hands every `.py` plugin to the interpreter it started (python/embedding.hpp).
#pragma once

namespace formsim::cli {

/// Installs the handler. Nothing of Python is loaded until a `.py` plugin is met.
void enablePythonPlugins();

}  // namespace formsim::cli
