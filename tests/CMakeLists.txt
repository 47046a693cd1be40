find_package(GTest REQUIRED)
include(GoogleTest)

# formsim_test(name SOURCES a.cpp ... DEPS formsim::x ...): one GoogleTest binary, its tests
# discovered into ctest. FORMSIM_SOURCE_DIR lets tests find scenarios and fixtures. Temporary
# files go under the build tree's test_tmp/, one folder per test and process, removed when the
# test passes (tests/support/test_tmpdir.cpp), so two runs at once never share a file.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test_tmp)
function(formsim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/test_tmpdir.cpp)
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest_main formsim_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/*.hpp
  target_compile_definitions(${name} PRIVATE
    FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FORMSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                       PROPERTIES ENVIRONMENT "TEST_TMPDIR=${PROJECT_BINARY_DIR}/test_tmp/"
                                  LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir support unit unit/localization unit/sensors batch integration invalid regression view python)
  get_filename_component(leaf ${dir} NAME)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT leaf IN_LIST FORMSIM_EXCLUDE)
    add_subdirectory(${dir})
  endif()
endforeach()
