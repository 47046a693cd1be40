formsim_module(sensors SOURCES laser.cpp DEPS formsim::core formsim::maps)
