formsim_test(qp_solver_test SOURCES qp_solver_test.cpp DEPS formsim::safety)
formsim_test(barrier_filter_test SOURCES barrier_filter_test.cpp DEPS formsim::safety)
