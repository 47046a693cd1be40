formsim_test(sensors_test SOURCES laser_test.cpp DEPS formsim::sensors formsim::maps)
