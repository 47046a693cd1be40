formsim_test(path_test SOURCES path_test.cpp track_test.cpp segment_grid_test.cpp DEPS formsim::path)
