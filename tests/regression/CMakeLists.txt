# Regression on error metrics through `formsim regress` (docs/regression.md): the cases of
# tests/regression/cases.yaml, generated from experiments/thesis.yaml (the one list of the
# thesis's runs) by scripts/thesis_runs.py, each compared with its checked-in baseline. One ctest
# per case, so a failure names its case; the ensemble cases run 20 members each.
set(FORMSIM_REGRESSION_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with PyYAML and h5py for the regression tests (Debian's /usr/bin/python3)")
set(_regression ${CMAKE_CURRENT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/experiments/thesis.yaml ${PROJECT_SOURCE_DIR}/scripts/thesis_runs.py)
execute_process(COMMAND ${FORMSIM_REGRESSION_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/thesis_runs.py
                        ids --regression
                OUTPUT_VARIABLE _cases RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _rc EQUAL 0)
  message(WARNING "tests/regression: cannot list the cases (${FORMSIM_REGRESSION_PYTHON}); skipped")
  return()
endif()
string(REPLACE "\n" ";" _cases "${_cases}")
foreach(case IN LISTS _cases)
  add_test(NAME regression.${case}
           COMMAND formsim regress ${_regression}/cases.yaml --case ${case} -j 2)
  set_tests_properties(regression.${case} PROPERTIES LABELS regression TIMEOUT 300)
endforeach()

# formsim's own scenarios beyond the thesis (formsim_cases.yaml, written by hand).
execute_process(COMMAND ${FORMSIM_REGRESSION_PYTHON} -c
                        "import sys, yaml; print('\\n'.join(c['id'] for c in yaml.safe_load(open(sys.argv[1]))['cases']))"
                        ${_regression}/formsim_cases.yaml
                OUTPUT_VARIABLE _own RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_regression}/formsim_cases.yaml)
if(_rc EQUAL 0)
  string(REPLACE "\n" ";" _own "${_own}")
  foreach(case IN LISTS _own)
    add_test(NAME regression.${case}
             COMMAND formsim regress ${_regression}/formsim_cases.yaml --case ${case} -j 2)
    set_tests_properties(regression.${case} PROPERTIES LABELS regression TIMEOUT 300)
  endforeach()
endif()

# formsim regress itself: both ways (a moved or rotated eight_offset passes, a worse controller
# fails), its JUnit report, exit codes, -j independence and the generated cases.yaml.
foreach(check translated rotated worse arrival_order junit bad_input jobs generated)
  add_test(NAME regression.regress.${check}
           COMMAND ${FORMSIM_REGRESSION_PYTHON} ${_regression}/regress_test.py
                   $<TARGET_FILE:formsim> ${check})
  set_tests_properties(regression.regress.${check} PROPERTIES LABELS regression TIMEOUT 300
                       ENVIRONMENT TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR})
endforeach()
