formsim_module(robot SOURCES volksbot.cpp odometry.cpp DEPS formsim::core)
