# Strict, position-aware YAML reading (file:line:key errors, did-you-mean, ranges, the resolved
# tree): below maps (ROS map YAML), scenario and batch, which all read YAML through it.
formsim_module(config SOURCES resolved_tree.cpp yaml_reader.cpp yaml_writer.cpp DEPS formsim::core yaml-cpp)
