formsim_test(robot_test SOURCES kinematics_test.cpp DEPS formsim::robot)
