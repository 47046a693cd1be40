#include "scenario_runs.hpp"

#include <stdexcept>

namespace formsim::testing_support {

ScenarioSpec loadShipped(const std::string& name, const std::vector<std::string>& overrides) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = overrides;
  return loadScenario(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", o,
                      registry);
}

RunResult runShipped(const std::string& name, const std::vector<std::string>& overrides) {
  const ScenarioSpec spec = loadShipped(name, overrides);
  return runScenario(spec, builtinControllers());
}

double metric(const RunResult& r, const std::string& robot, const std::string& name) {
  for (const RobotResult& rr : r.robots)
    if (rr.name == robot) return rr.metrics.at(name);
  throw std::out_of_range("no robot " + robot);
}

}  // namespace formsim::testing_support
