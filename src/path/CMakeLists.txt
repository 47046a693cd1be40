formsim_module(path SOURCES path.cpp generators.cpp track.cpp DEPS formsim::core)
