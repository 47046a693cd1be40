formsim_test(batch_test SOURCES experiment_test.cpp sweep_test.cpp sweep_parts_test.cpp
                        sweep_isolation_test.cpp io_format_test.cpp regress_test.cpp
                        child_process_test.cpp text_formats_test.cpp scene_file_test.cpp
             DEPS formsim::batch nlohmann_json::nlohmann_json)
formsim_test(batch_cli_test SOURCES batch_cli_test.cpp DEPS formsim::batch)
target_compile_definitions(batch_cli_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>")
add_dependencies(batch_cli_test formsim)

# A real single-node Slurm cluster runs an experiment as a job array plus a dependent merge job;
# it needs root and Debian's slurm-wlm and munge, and is skipped (77) without them.
add_test(NAME batch.slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:formsim>)
set_tests_properties(batch.slurm_array PROPERTIES LABELS "slurm;slow" SKIP_RETURN_CODE 77
                     TIMEOUT 900)

# Single-byte flips of a run and a sweep file (a sparse sample of scripts/corrupt_files.py): no
# crash, hang or exit 1 from info, export or merge. It also damages the formsim 0.1.0 files with
# variable-length strings, where libhdf5 itself crashes and the child process must hold.
add_test(NAME batch.corrupt_files
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/corrupt_files.py
                 --formsim $<TARGET_FILE:formsim> --step 397 --check)
add_test(NAME batch.corrupt_old_files
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/corrupt_files.py
                 --formsim $<TARGET_FILE:formsim> --step 251 --start 49 --check --files
                 ${PROJECT_SOURCE_DIR}/tests/data/invalid/h5/old_run.h5
                 ${PROJECT_SOURCE_DIR}/tests/data/invalid/h5/old_sweep.h5)
set_tests_properties(batch.corrupt_files batch.corrupt_old_files PROPERTIES LABELS slow
                     TIMEOUT 900)

# Faults (docs/testing.md): the binary on a full tmpfs, under ulimit -v, with its folder taken
# away, under signals, and with the k-th write, sync or rename failing through an LD_PRELOAD
# shim. The shim is built without the sanitizers (it is loaded into the binary's process).
add_library(formsim_fault_shim MODULE ${PROJECT_SOURCE_DIR}/tests/support/fault_shim.c)
target_compile_options(formsim_fault_shim PRIVATE -Wall -Wextra -Werror)
target_link_libraries(formsim_fault_shim PRIVATE dl)
formsim_test(faults_test SOURCES faults_test.cpp DEPS formsim::batch)
target_compile_definitions(faults_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>"
                           FORMSIM_FAULT_SHIM="$<TARGET_FILE:formsim_fault_shim>")
add_dependencies(faults_test formsim formsim_fault_shim)

