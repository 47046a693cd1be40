formsim_test(config_test SOURCES resolved_tree_test.cpp yaml_writer_test.cpp yaml_reader_test.cpp DEPS formsim::config)
target_compile_definitions(config_test PRIVATE FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
