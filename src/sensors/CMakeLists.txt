formsim_module(sensors SOURCES beam_mask.cpp laser.cpp DEPS formsim::core formsim::maps)
