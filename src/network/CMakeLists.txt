formsim_module(network SOURCES network.cpp DEPS formsim::core)
