// The formsim subcommands. Each registers itself on the CLI11 app and records its exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace formsim::cli {

void addCommands(CLI::App& app);
int exitCode();
/// Records the exit code of the subcommand that ran (main returns it).
void setExitCode(int code);

/// Runs `body`, mapping ConfigError to exit code 2 and other exceptions to 1, each with one
/// clear message on stderr.
int guarded(const std::function<int()>& body);

}  // namespace formsim::cli
