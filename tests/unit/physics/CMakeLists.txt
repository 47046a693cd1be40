formsim_test(physics_test SOURCES world_test.cpp free_flight_test.cpp box2d_timer_test.cpp
             DEPS formsim::physics box2d::box2d)
