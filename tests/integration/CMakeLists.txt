formsim_test(sim_test SOURCES giovanni_sim_test.cpp determinism_test.cpp formation_test.cpp
                      scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
formsim_test(cli_test SOURCES cli_test.cpp DEPS formsim::io)
target_compile_definitions(cli_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>")
add_dependencies(cli_test formsim)
