formsim_test(support_test SOURCES tmpdir_test.cpp)
