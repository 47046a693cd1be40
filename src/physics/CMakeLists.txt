formsim_module(physics SOURCES world.cpp box2d_timer.cpp DEPS formsim::core formsim::spatial)
target_link_libraries(formsim_physics PRIVATE box2d::box2d)
