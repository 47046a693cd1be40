find_package(benchmark REQUIRED)

function(formsim_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark_main formsim_warnings)
  target_compile_definitions(${name} PRIVATE FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(dir sim localization scale safety)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST FORMSIM_EXCLUDE)
    add_subdirectory(${dir})
  endif()
endforeach()
