formsim_test(core_test SOURCES coarse_atan2_test.cpp random_test.cpp params_test.cpp schema_test.cpp
  DEPS formsim::core)
