formsim_module(safety
  SOURCES qp_solver.cpp
  DEPS formsim::core)
