# formsim view (src/view): the packer in C++ (GoogleTest), the page's pure logic in node's test
# runner, and the pages themselves in headless Chromium (pytest + selenium, label `browser`).
formsim_test(view_test SOURCES view_test.cpp DEPS formsim::view formsim::io formsim::scenario
                                               formsim::sim yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(view_test PRIVATE FORMSIM_CLI="$<TARGET_FILE:formsim>"
                                             FORMSIM_PLUGIN_NO_ENTRY="$<TARGET_FILE:plugin_no_entry>")
add_dependencies(view_test formsim plugin_no_entry)

# `formsim view` opens no file but the run file (strace: no map, no scenario, no temporary).
add_test(NAME view.reads_only_the_run_file
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_reads_only_the_run_file.sh
                 $<TARGET_FILE:formsim> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/test_tmp/view_reads_only_the_run_file)
set_tests_properties(view.reads_only_the_run_file PROPERTIES TIMEOUT 300)

find_program(FORMSIM_NODE node)
if(NOT FORMSIM_NODE)
  message(FATAL_ERROR "node (Debian: nodejs) is needed for the view page's tests in tests/view; "
                      "scripts/setup.sh installs it")
endif()
file(GLOB view_js_tests ${CMAKE_CURRENT_SOURCE_DIR}/*.test.mjs)
add_test(NAME view.page_logic COMMAND ${FORMSIM_NODE} --test ${view_js_tests})

# The browser tests open pages of the Release binary; under the sanitizers formsim and the
# 1,000-robot run would be slow for no gain (the page is the same bytes), so they are left out.
if(NOT FORMSIM_SANITIZE AND NOT FORMSIM_TSAN)
  set(browser_env "FORMSIM_CLI=$<TARGET_FILE:formsim>" "FORMSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                  "TEST_TMPDIR=${PROJECT_BINARY_DIR}/test_tmp/")
  add_test(NAME view.browser
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_view_browser.py -m "not perf")
  set_tests_properties(view.browser PROPERTIES LABELS browser ENVIRONMENT "${browser_env}"
                                               TIMEOUT 600)
  add_test(NAME view.browser_perf
           COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_view_browser.py -m perf)
  set_tests_properties(view.browser_perf PROPERTIES LABELS "browser;slow"
                                                    ENVIRONMENT "${browser_env}" TIMEOUT 1200)
endif()
