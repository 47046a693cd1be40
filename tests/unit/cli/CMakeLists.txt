formsim_test(cli_unit_test SOURCES heap_test.cpp DEPS formsim_cli)
