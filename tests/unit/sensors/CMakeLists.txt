formsim_test(sensors_test SOURCES beam_mask_test.cpp laser_test.cpp DEPS formsim::sensors formsim::maps)
