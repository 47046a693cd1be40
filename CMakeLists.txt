cmake_minimum_required(VERSION 3.25)
project(formsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FORMSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FORMSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(FORMSIM_EXCLUDE "" CACHE STRING "Subsystems to leave out of the build (developer use)")

# Floating-point results must not depend on the optimisation level: no FMA contraction, no
# fast-math, no host-specific instruction sets. The golden hashes hold in Debug and Release.
add_library(formsim_warnings INTERFACE)
target_compile_options(formsim_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror -ffp-contract=off)
include(cmake/sanitizers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
# HDF5 is linked statically: Debian's shared libhdf5 needs libcurl for its S3 driver, and with it
# about 30 libraries (gnutls, kerberos, LDAP, ...) that every formsim process then loads, ~9 ms
# of a run's start-up; formsim uses none of them, and the static archive of the same package
# needs only libsz and zlib. --as-needed drops what FindHDF5 lists for the archive but formsim
# never references.
set(HDF5_USE_STATIC_LIBRARIES ON)
find_package(HDF5 REQUIRED COMPONENTS C)
add_link_options(LINKER:--as-needed)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# The git revision is recorded in every output file.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE FORMSIM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT FORMSIM_GIT_REVISION)
  set(FORMSIM_GIT_REVISION "unknown")
endif()

add_subdirectory(src)

if(FORMSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORMSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FORMSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# `cmake --install` puts formsim, the headers a controller plugin needs and a CMake package
# (find_package(formsim) -> formsim::plugin) under the prefix.
include(CMakePackageConfigHelpers)
foreach(dir core path network control)
  install(DIRECTORY src/${dir}/ DESTINATION include/formsim/${dir} FILES_MATCHING PATTERN "*.hpp")
endforeach()
# The scan a controller is given (Observation::scan), a value type without the laser behind it.
install(FILES src/sensors/laser_scan.hpp DESTINATION include/formsim/sensors)
configure_file(cmake/formsimConfig.cmake.in ${PROJECT_BINARY_DIR}/formsimConfig.cmake @ONLY)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/formsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/formsimConfig.cmake ${PROJECT_BINARY_DIR}/formsimConfigVersion.cmake
        DESTINATION lib/cmake/formsim)
