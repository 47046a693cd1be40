formsim_test(localization_test
  SOURCES map_test.cpp likelihood_field_test.cpp particle_filter_test.cpp amcl_test.cpp
  DEPS formsim::localization formsim::sensors formsim::maps)
