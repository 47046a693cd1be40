formsim_test(localization_test
  SOURCES particle_filter_test.cpp amcl_test.cpp amcl_golden_test.cpp
  DEPS formsim::localization formsim::sensors formsim::maps)
