// What the formsim command needs from the Python package to load `.py` plugins: the package's
// extension (formsim._core) publishes this table as the capsule formsim._core._embedding, and
// the package's small host library (python_host.cpp, libformsim_python_host.so) starts an
// interpreter inside the formsim command, imports the package and hands the table over. The
// command is built from the same tree as the package: the table has no ABI of its own beyond
// its version.
#pragma once

#include "control/plugin.hpp"
#include "io/child_process.hpp"

namespace formsim {

inline constexpr int kEmbeddingVersion = 1;
inline constexpr const char* kEmbeddingCapsule = "formsim._core._embedding";

struct PythonEmbedding {
  int version = kEmbeddingVersion;
  ScriptPluginHandler load_plugin = nullptr;  ///< imports a `.py` plugin into a registry
  ForkHooks fork_hooks;                       ///< the interpreter's side of a fork
};

/// The table of this build (the fork hooks are installed into io's ChildProcess already).
const PythonEmbedding& pythonEmbedding();

}  // namespace formsim

/// The host library's entry point: starts Python (once; `python` is the interpreter whose
/// prefix and sys.executable it takes), imports the formsim package that sits beside the host
/// and returns its table, or null with the reason in `error` (a Python traceback included).
/// It returns with the GIL released: every call into Python takes it.
extern "C" const formsim::PythonEmbedding* formsim_python_start(const char* python,
                                                                std::string* error);
inline constexpr const char* kPythonStartSymbol = "formsim_python_start";
