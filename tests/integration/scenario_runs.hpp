// Shared helpers of the integration tests: load a shipped scenario with overrides and run it.
#pragma once

#include <string>
#include <vector>

#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim::testing_support {

ScenarioSpec loadShipped(const std::string& name, const std::vector<std::string>& overrides = {});
RunResult runShipped(const std::string& name, const std::vector<std::string>& overrides = {});
double metric(const RunResult& r, const std::string& robot, const std::string& name);

}  // namespace formsim::testing_support
