# formsim_maps is defined in src/localization (processed later; CMake resolves it at generation).
formsim_module(sensors SOURCES laser.cpp DEPS formsim::core formsim_maps)
