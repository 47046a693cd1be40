# Two libraries: formsim::maps (grids, ROS map loading, distance fields, ray casting) sits below
# formsim::sensors (the laser casts on the grid); formsim::localization (AMCL) sits above both.
formsim_module(maps
  SOURCES occupancy_map.cpp ros_map.cpp likelihood_field.cpp ray_cast.cpp
  DEPS formsim::core)
target_link_libraries(formsim_maps PRIVATE yaml-cpp)

formsim_module(localization
  SOURCES kld.cpp motion_model.cpp sensor_model.cpp particle_filter.cpp amcl.cpp
  DEPS formsim::core formsim_maps formsim_sensors)
