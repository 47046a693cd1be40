formsim_test(spatial_test SOURCES point_grid_test.cpp DEPS formsim::spatial)
