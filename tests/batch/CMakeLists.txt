formsim_test(batch_test SOURCES experiment_test.cpp sweep_test.cpp sweep_parts_test.cpp
                        sweep_isolation_test.cpp io_format_test.cpp regress_test.cpp
             DEPS formsim::batch)
formsim_test(batch_cli_test SOURCES batch_cli_test.cpp DEPS formsim::batch)
target_compile_definitions(batch_cli_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>")
add_dependencies(batch_cli_test formsim)

# A real single-node Slurm cluster runs an experiment as a job array plus a dependent merge job;
# it needs root and Debian's slurm-wlm and munge, and is skipped (77) without them.
add_test(NAME batch.slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:formsim>)
set_tests_properties(batch.slurm_array PROPERTIES LABELS "slurm;slow" SKIP_RETURN_CODE 77
                     TIMEOUT 900)
