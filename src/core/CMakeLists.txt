formsim_module(core SOURCES random.cpp params.cpp DEPS Eigen3::Eigen)
