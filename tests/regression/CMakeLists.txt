# Regression on error metrics: every regression case of experiments/thesis.yaml (the one list of
# the thesis's runs) is run fresh and compared with its checked-in baseline (docs/regression.md).
# One ctest per case, so a failure names its case.
set(FORMSIM_REGRESSION_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with PyYAML for the regression driver (Debian's /usr/bin/python3)")
set(_regression ${CMAKE_CURRENT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/experiments/thesis.yaml ${PROJECT_SOURCE_DIR}/scripts/thesis_runs.py)
execute_process(COMMAND ${FORMSIM_REGRESSION_PYTHON} ${_regression}/compare.py --list
                OUTPUT_VARIABLE _cases RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _rc EQUAL 0)
  message(WARNING "tests/regression: cannot list the cases (${FORMSIM_REGRESSION_PYTHON}); skipped")
  return()
endif()
string(REPLACE "\n" ";" _cases "${_cases}")
foreach(case IN LISTS _cases)
  add_test(NAME regression.${case}
           COMMAND ${FORMSIM_REGRESSION_PYTHON} ${_regression}/compare.py
                   --formsim $<TARGET_FILE:formsim> --case ${case} -j 2)
  set_tests_properties(regression.${case} PROPERTIES LABELS regression TIMEOUT 300)
endforeach()

# The regression bites: deliberately worse controller settings must fail the comparison.
add_test(NAME regression.bites
         COMMAND ${FORMSIM_REGRESSION_PYTHON} ${_regression}/bite_test.py $<TARGET_FILE:formsim>)
set_tests_properties(regression.bites PROPERTIES LABELS regression TIMEOUT 300)
