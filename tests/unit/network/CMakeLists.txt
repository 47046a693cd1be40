formsim_test(network_test SOURCES network_test.cpp DEPS formsim::network)
