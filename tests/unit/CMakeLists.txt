# Unit tests mirror src/: tests/unit/<module>/ holds the tests of src/<module>/, one
# add_subdirectory per module (localization/ and sensors/ are added by tests/CMakeLists.txt).
foreach(module core path control robot network physics)
  add_subdirectory(${module})
endforeach()

formsim_test(params_test SOURCES params_test.cpp DEPS formsim::core)
formsim_test(scenario_test SOURCES scenario_test.cpp DEPS formsim::scenario)
