formsim_test(core_test SOURCES random_test.cpp core/params_test.cpp core/schema_test.cpp DEPS formsim::core)
formsim_test(path_test SOURCES path_test.cpp DEPS formsim::path)
formsim_test(control_test SOURCES giovanni_law_test.cpp announcer_test.cpp DEPS formsim::control)
formsim_test(robot_test SOURCES kinematics_test.cpp DEPS formsim::robot)
formsim_test(network_test SOURCES network_test.cpp DEPS formsim::network)
formsim_test(scenario_test SOURCES scenario/scenario_test.cpp scenario/schema_sections_test.cpp
             DEPS formsim::scenario)
formsim_test(list_test SOURCES scenario/list_test.cpp DEPS formsim_cli)

# The parameter tables in docs/ are what `formsim list <section> --markdown` prints.
add_test(NAME docs.tables_match_schema
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/gen_docs.sh --check $<TARGET_FILE:formsim>)
# Every section's --json output parses.
foreach(section controllers laser amcl body encoders paths network world physics record metrics)
  add_test(NAME list.json.${section}
           COMMAND sh -c "$<TARGET_FILE:formsim> list ${section} --json | /usr/bin/python3 -c 'import json, sys; d = json.load(sys.stdin); assert d and all(s[\"params\"] for s in d)'")
endforeach()
