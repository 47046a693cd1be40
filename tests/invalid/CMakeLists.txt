# The bad-input suite (tests/data/invalid/<group>/): one ctest per case, each running the formsim
# binary of this build tree, so the ASan+UBSan tree runs every case under the sanitizers too.
file(GLOB_RECURSE invalid_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/invalid/*)
formsim_test(invalid_inputs_test SOURCES invalid_inputs_test.cpp DEPS yaml-cpp formsim::io)
target_compile_definitions(invalid_inputs_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>"
                                                       FORMSIM_MIN_INVALID_CASES=280)
add_dependencies(invalid_inputs_test formsim)
# Cases are discovered when the binary is built: a changed, added or removed case file rebuilds
# it (the list file changes when a file is added or removed).
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/invalid_inputs.list CONTENT "${invalid_inputs}")
set_source_files_properties(invalid_inputs_test.cpp PROPERTIES OBJECT_DEPENDS
                            "${invalid_inputs};${CMAKE_CURRENT_BINARY_DIR}/invalid_inputs.list")
