// Writing a YAML tree as text: the resolved scenario and experiment, which formsim stores in
// every file and hashes, so the text must stay exactly what yaml-cpp's emitter writes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "config/resolved_tree.hpp"

namespace formsim {

/// The text `YAML::Emitter << node` gives, byte for byte, about three times faster on a
/// scenario: a scalar that the emitter would write plain and unchanged (a number, a name) is
/// written as it is, without the emitter's character-by-character check; everything else goes
/// through the emitter. A tree with a node reached twice (which the emitter writes with an
/// anchor and an alias) is handed to the emitter whole.
std::string writeYaml(const YAML::Node& node);

/// The text `YAML::Emitter << map.toYaml()` gives, without building that tree: a resolved
/// scenario's text (config/resolved_tree.hpp).
std::string writeYaml(const ResolvedMap& map);

}  // namespace formsim
