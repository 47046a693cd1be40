// Runs the formsim binary a test was built against (FORMSIM_CLI) with a shell argument string,
// stderr merged into stdout: what the CLI tests read and the exit code they check.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace formsim::testing_support {

struct CliResult {
  int code;         ///< exit status, -1 when killed by a signal
  std::string out;  ///< stdout and stderr, in order
};

inline CliResult runCli(const std::string& args) {
  FILE* p = popen((std::string(FORMSIM_CLI) + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace formsim::testing_support
