formsim_module(path SOURCES path.cpp generators.cpp DEPS formsim::core)
