formsim_module(scenario SOURCES sections.cpp loader.cpp start_check.cpp formation_check.cpp
  DEPS formsim::core formsim::config formsim::path formsim::control formsim::sim yaml-cpp)
