formsim_test(physics_test SOURCES world_test.cpp free_flight_test.cpp DEPS formsim::physics)
