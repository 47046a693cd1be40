formsim_module(control
  SOURCES giovanni_law.cpp path_tracker.cpp giovanni_controller.cpp leader_controller.cpp announcer.cpp
          point_order.cpp follower_base.cpp distance_follower.cpp offset_follower.cpp wander_controller.cpp
          formation_law.cpp formation_peers.cpp separation_bearing.cpp separation_separation.cpp
          consensus_controller.cpp virtual_structure.cpp localization_gate.cpp registry.cpp plugin_loader.cpp
  DEPS formsim::core formsim::path)
target_link_libraries(formsim_control PRIVATE ${CMAKE_DL_LIBS})
