// `formsim view FILE [-o PAGE.html] [--force]`: a self-contained replay page of a run file, or
// the table and plots of a sweep file (issue 13; docs/viewer.md).
#pragma once

#include <CLI/CLI.hpp>

namespace formsim::cli {

/// Registers `view`.
void addViewCommand(CLI::App& app);

}  // namespace formsim::cli
