formsim_module(scenario SOURCES yaml_reader.cpp loader.cpp
  DEPS formsim::core formsim::path formsim::control formsim::sim yaml-cpp)
