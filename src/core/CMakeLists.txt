formsim_module(core SOURCES cpu_features.cpp random.cpp params.cpp formation_goal.cpp DEPS Eigen3::Eigen)
