formsim_test(scenario_test SOURCES scenario_test.cpp schema_sections_test.cpp start_check_test.cpp formation_check_test.cpp
                           loader_source_test.cpp
             DEPS formsim::scenario)
formsim_test(list_test SOURCES list_test.cpp DEPS formsim_cli)

# The parameter tables in docs/ are what `formsim list <section> --markdown` prints.
add_test(NAME docs.tables_match_schema
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/gen_docs.sh --check $<TARGET_FILE:formsim>)
# Every section's --json output parses.
foreach(section controllers laser amcl body encoders paths network world physics record metrics)
  add_test(NAME list.json.${section}
           COMMAND sh -c "$<TARGET_FILE:formsim> list ${section} --json | /usr/bin/python3 -c 'import json, sys; d = json.load(sys.stdin); assert d and all(s[\"params\"] for s in d)'")
endforeach()
