// The formsim subcommands. Each registers itself on the CLI11 app and records its exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace formsim::cli {

void addCommands(CLI::App& app);
int exitCode();
/// Records the exit code of the subcommand that ran (main returns it).
void setExitCode(int code);

/// Runs `body`, mapping ConfigError to exit code 2 and other exceptions to 1, each with one
/// clear message on stderr.
int guarded(const std::function<int()>& body);

/// One metric of one robot of a run.
struct MetricLine {
  std::string robot, metric;
  double value = 0.0;
};

/// A run's metrics as `formsim run` and `formsim info` print them: a header line, then a line
/// per metric (robot, metric, value to 6 digits in fixed columns), each line begun by `indent`.
std::string metricTable(const std::vector<MetricLine>& lines, const std::string& indent = "");

}  // namespace formsim::cli
