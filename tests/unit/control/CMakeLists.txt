formsim_test(control_test SOURCES giovanni_law_test.cpp announcer_test.cpp offset_follower_test.cpp
             distance_follower_test.cpp point_order_test.cpp wander_controller_test.cpp
             plugin_loader_test.cpp formation_law_test.cpp DEPS formsim::control)
