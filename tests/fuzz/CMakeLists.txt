# The libFuzzer harnesses (FORMSIM_FUZZ=ON, clang only: scripts/build.sh fuzz). Each harness is
# one executable; scripts/fuzz.sh runs them (docs/testing.md, "Fuzzing").
set(formsim_fuzz_harnesses fuzz_scenario fuzz_experiment fuzz_set fuzz_map fuzz_h5 fuzz_journal)
add_custom_target(formsim_fuzzers)
foreach(harness ${formsim_fuzz_harnesses})
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE formsim::batch formsim_warnings)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${harness} PRIVATE FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(formsim_fuzzers ${harness})
endforeach()

# Seeds made by formsim's writers and the dictionaries (an ordinary program, same sanitizers).
add_executable(fuzz_prepare fuzz_prepare.cpp)
target_link_libraries(fuzz_prepare PRIVATE formsim::batch formsim_warnings)
target_compile_definitions(fuzz_prepare PRIVATE FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(formsim_fuzzers fuzz_prepare)
