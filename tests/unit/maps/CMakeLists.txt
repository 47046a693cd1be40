formsim_test(maps_test
  SOURCES map_test.cpp likelihood_field_test.cpp ray_cast_test.cpp world_test.cpp
  DEPS formsim::maps Threads::Threads)
