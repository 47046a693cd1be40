# The formsim Python package (src/python) under pytest, against this build tree's module and
# formsim binary (conftest.py refuses an installed copy).
if(TARGET formsim_python)
  add_test(NAME python.package
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   --basetemp ${PROJECT_BINARY_DIR}/test_tmp/python.package
                   ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.package PROPERTIES
    ENVIRONMENT "FORMSIM_BUILD_DIR=${PROJECT_BINARY_DIR};FORMSIM_CLI=$<TARGET_FILE:formsim>"
    LABELS python TIMEOUT 300)
endif()
