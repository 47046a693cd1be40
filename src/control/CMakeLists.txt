formsim_module(control
  SOURCES giovanni_law.cpp path_tracker.cpp giovanni_controller.cpp leader_controller.cpp
          follower_base.cpp distance_follower.cpp offset_follower.cpp registry.cpp
  DEPS formsim::core formsim::path)
