# The world as sensors and localisation see it: occupancy grids, ROS map loading, exact distance
# fields and ray casting. Below formsim::sensors (the laser casts on the grid) and
# formsim::localization (AMCL weighs scans in the fields).
formsim_module(maps
  SOURCES occupancy_map.cpp ros_map.cpp likelihood_field.cpp ray_cast.cpp map_fields.cpp
          world.cpp
  DEPS formsim::core formsim::config)
target_link_libraries(formsim_maps PRIVATE yaml-cpp)
