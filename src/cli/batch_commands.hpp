// The batch subcommands: sweep, merge, info and export (docs/batch.md).
#pragma once

#include <CLI/CLI.hpp>

namespace formsim::cli {

/// Registers sweep, merge, info and export on `app`.
void addBatchCommands(CLI::App& app);

}  // namespace formsim::cli
