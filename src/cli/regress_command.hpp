// `formsim regress CASES.yaml [--update] [--junit FILE]`: regression cases that guard behaviour
// (batch/regress.hpp, docs/regression.md). Exit 0 all within tolerance, 1 a regression, 2 bad
// input (file:line:key) or a missing baseline.
#pragma once

#include <CLI/CLI.hpp>

namespace formsim::cli {

void addRegressCommand(CLI::App& app);

}  // namespace formsim::cli
