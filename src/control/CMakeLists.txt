formsim_module(control
  SOURCES giovanni_law.cpp path_tracker.cpp giovanni_controller.cpp registry.cpp
  DEPS formsim::core formsim::path)
