// The one check of an output path before formsim does the work that produces the file (run,
// sweep, merge, export): a bad path is bad input (exit 2) and must not cost a whole simulation.
#pragma once

#include <string>

namespace formsim {

/// Throws ConfigError naming `path` when formsim could not write its output there: an empty
/// path, an existing directory or other non-regular file, a folder that is missing, is not a
/// folder or refuses a new file, or (unless `force`) an existing file.
void checkOutputPath(const std::string& path, bool force);

}  // namespace formsim
