formsim_module(path SOURCES path.cpp generators.cpp track.cpp segment_grid.cpp DEPS formsim::core formsim::spatial)
