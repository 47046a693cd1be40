formsim_module(safety
  SOURCES qp_solver.cpp barrier_filter.cpp
  DEPS formsim::core formsim::network formsim::sensors)
