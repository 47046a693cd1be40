# One library per subsystem; layers point one way (core at the bottom, cli on top).
function(formsim_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(formsim_${name} STATIC ${M_SOURCES})
  add_library(formsim::${name} ALIAS formsim_${name})
  target_include_directories(formsim_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include/formsim>)
  target_link_libraries(formsim_${name} PUBLIC ${M_DEPS} PRIVATE formsim_warnings)
endfunction()

foreach(module core spatial config maps path physics robot network control sensors localization safety metrics sim
               scenario io batch view cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND
     NOT module IN_LIST FORMSIM_EXCLUDE)
    add_subdirectory(${module})
  endif()
endforeach()
