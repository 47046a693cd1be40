formsim_test(sim_unit_test SOURCES record_test.cpp DEPS formsim::sim)
