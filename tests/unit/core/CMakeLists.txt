formsim_test(core_test SOURCES random_test.cpp DEPS formsim::core)
