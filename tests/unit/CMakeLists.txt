formsim_test(core_test SOURCES random_test.cpp core/params_test.cpp core/schema_test.cpp DEPS formsim::core)
formsim_test(path_test SOURCES path_test.cpp DEPS formsim::path)
formsim_test(control_test SOURCES giovanni_law_test.cpp announcer_test.cpp DEPS formsim::control)
formsim_test(robot_test SOURCES kinematics_test.cpp DEPS formsim::robot)
formsim_test(network_test SOURCES network_test.cpp DEPS formsim::network)
formsim_test(scenario_test SOURCES scenario/scenario_test.cpp scenario/schema_sections_test.cpp
             DEPS formsim::scenario)
