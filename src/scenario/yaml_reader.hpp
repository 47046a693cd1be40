// The strict YAML reader moved to src/config/ (below maps, which reads ROS map YAML with it);
// this header forwards for includers not yet updated (batch/experiment.cpp).
#pragma once

#include "config/yaml_reader.hpp"
