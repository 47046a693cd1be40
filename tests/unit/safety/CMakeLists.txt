formsim_test(qp_solver_test SOURCES qp_solver_test.cpp DEPS formsim::safety)
