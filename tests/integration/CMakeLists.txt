formsim_test(sim_test SOURCES giovanni_sim_test.cpp determinism_test.cpp formation_test.cpp
                      recording_test.cpp
                      localization_test.cpp
                      scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
formsim_test(gate_ensemble_test SOURCES gate_ensemble_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim LABELS slow)
formsim_test(fidelity_test SOURCES odometry_fidelity_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
formsim_test(cli_test SOURCES cli_test.cpp DEPS formsim::io formsim::scenario nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>")
add_dependencies(cli_test formsim)

# Test-only plugins that must be refused, and the installed-package plugin round trip.
foreach(plugin no_entry taken_name odd_text)
  add_library(plugin_${plugin} MODULE ${PROJECT_SOURCE_DIR}/tests/data/plugins/${plugin}.cpp)
  target_include_directories(plugin_${plugin} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(plugin_${plugin} PRIVATE Eigen3::Eigen formsim_warnings)
  add_dependencies(cli_test plugin_${plugin})
endforeach()
target_compile_definitions(cli_test PRIVATE
  FORMSIM_PLUGIN_NO_ENTRY="$<TARGET_FILE:plugin_no_entry>"
  FORMSIM_PLUGIN_TAKEN_NAME="$<TARGET_FILE:plugin_taken_name>"
  FORMSIM_PLUGIN_ODD_TEXT="$<TARGET_FILE:plugin_odd_text>")
add_test(NAME PluginInstall.BuildsAndRunsTheExample
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin_install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(PluginInstall.BuildsAndRunsTheExample PROPERTIES TIMEOUT 300)

# Issue 10: followers order the leader's points by index under jitter and loss (30 seeds each).
formsim_test(message_order_test SOURCES message_order_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
# Issue 10: Algorithm 2's speed_rule: along_track in all four quadrants of the offset.
formsim_test(speed_rule_test SOURCES speed_rule_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
# Issue 12: the wander controller by simulation; `formsim generate` and its shipped scenarios.
formsim_test(swarm_test SOURCES wander_test.cpp generate_test.cpp DEPS formsim_cli)
target_compile_definitions(swarm_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>")
add_dependencies(swarm_test formsim)
# Issue 12: no heap allocation in the tick loop (a counting operator new of its own binary).
formsim_test(tick_allocation_test SOURCES tick_allocation_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
# Issue 24: the baseline formation controllers (l-psi, l-l, consensus, virtual structure)
# converge by simulation from offset starts.
formsim_test(baseline_formation_test SOURCES baseline_formation_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
# Issue 24: the barrier-certificate safety filter by simulation (crossing, swap of 8, brake).
formsim_test(safety_filter_test SOURCES safety_filter_test.cpp scenario_runs.cpp
             DEPS formsim::scenario formsim::sim)
