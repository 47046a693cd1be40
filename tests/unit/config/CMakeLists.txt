formsim_test(config_test SOURCES yaml_writer_test.cpp yaml_reader_test.cpp DEPS formsim::config)
target_compile_definitions(config_test PRIVATE FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
