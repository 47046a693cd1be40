// Every formsim HDF5 file names what it is in its root attribute `kind` ("run", "sweep").
#pragma once

#include <string>

namespace formsim {

/// The kind of the formsim file at `path`. Throws ConfigError when it is missing, not HDF5, or
/// has no `kind`.
std::string fileKind(const std::string& path);

/// Throws ConfigError naming the file unless it is a formsim file of kind `expected`.
void requireFileKind(const std::string& path, const std::string& expected);

}  // namespace formsim
