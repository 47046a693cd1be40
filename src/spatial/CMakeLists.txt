formsim_module(spatial SOURCES point_grid.cpp DEPS formsim::core)
