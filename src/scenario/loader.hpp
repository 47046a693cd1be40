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

/// A scenario's YAML as parsed, and the file that its errors name and that its relative paths
/// (maps, CSV paths, plugins) and its default name come from: the file it was read from, or the
/// name a caller gives its text. Loading reads the tree and never changes it (overrides go to a
/// copy), so one parse serves any number of loads, one at a time.
struct ParsedScenario {
  std::string file;
  YAML::Node root;
};

/// Reads and parses a scenario file (a syntax error, a repeated key: ConfigError).
ParsedScenario parseScenarioFile(const std::string& file);
/// Parses scenario text; `file` is named in its errors with the text's own lines.
ParsedScenario parseScenarioText(const std::string& text, const std::string& file);

/// Loads, overrides and validates a scenario. Plugins named in the file are loaded into
/// `registry` first. Throws ConfigError.
ScenarioSpec loadScenario(const std::string& file, const LoadOptions& options,
                          ControllerRegistry& registry);
/// The same from a scenario already parsed: the spec, and every error, as from its file.
ScenarioSpec loadScenario(const ParsedScenario& scenario, const LoadOptions& options,
                          ControllerRegistry& registry);

/// `spec` with every robot at `starts` (one pose per robot, in order), as if the file gave them:
/// the AMCL initial pose where the file leaves it to the start follows, and the starts are
/// checked as the loader checks them (ConfigError naming robots.<name>.start). The resolved
/// text (provenance) is left as loaded.
ScenarioSpec withStarts(const ScenarioSpec& spec, const std::vector<Pose2>& starts);

/// Whether `name` may name a robot: [A-Za-z_][A-Za-z0-9_-]*, at most kMaxRobotNameLength
/// characters, so that it is one HDF5 group, one --set key component and a plain JSON string.
constexpr std::size_t kMaxRobotNameLength = 64;
bool isValidRobotName(const std::string& name);
/// Why `name` may not name a robot, "" when it may.
std::string robotNameProblem(const std::string& name);

/// Applies "dotted.key=value" overrides to a YAML tree (values parsed as YAML, so numbers,
/// booleans and [lists] work). Records the overridden keys and, in `file_lines`, the line of
/// each one the tree already had. Throws ConfigError("--set", ...).
void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                    std::set<std::string>& overridden,
                    std::map<std::string, int>* file_lines = nullptr);

}  // namespace formsim
