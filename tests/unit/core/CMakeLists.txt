formsim_test(core_test SOURCES random_test.cpp params_test.cpp schema_test.cpp DEPS formsim::core)
