formsim_module(scenario SOURCES yaml_reader.cpp sections.cpp loader.cpp
  DEPS formsim::core formsim::path formsim::control formsim::sim yaml-cpp)
