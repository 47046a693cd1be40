// Scenario files: YAML -> validated, immutable ScenarioSpec. The schema is documented in
// docs/scenario.md; every error names the file, the line and the dotted key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "sim/spec.hpp"

namespace formsim {

struct LoadOptions {
  std::vector<std::string> overrides;  ///< "dotted.key=value", applied in order
  std::optional<std::uint64_t> seed;   ///< replaces `seed:`
  /// Unknown keys in a ROS map YAML are errors, not warnings (ScenarioSpec::warnings).
  bool strict = false;
};

/// Loads, overrides and validates a scenario. Plugins named in the file are loaded into
/// `registry` first. Throws ConfigError.
ScenarioSpec loadScenario(const std::string& file, const LoadOptions& options,
                          ControllerRegistry& registry);

/// Applies "dotted.key=value" overrides to a YAML tree (values parsed as YAML, so numbers,
/// booleans and [lists] work). Records the overridden keys and, in `file_lines`, the line of
/// each one the tree already had. Throws ConfigError("--set", ...).
void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                    std::set<std::string>& overridden,
                    std::map<std::string, int>* file_lines = nullptr);

}  // namespace formsim
