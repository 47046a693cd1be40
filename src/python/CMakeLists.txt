# `import formsim`: the extension formsim._core over the libraries the CLI uses, and the pure
# Python package beside it (formsim/). Both land in <build>/python/formsim/, so that the tests
# import the build tree (PYTHONPATH=<build>/python), and install into the prefix's
# lib/python3.<minor>/dist-packages, which /usr/bin/python3 searches for /usr/local.
# Sanitizer and fuzz builds leave it out: their libraries cannot load into an uninstrumented
# interpreter.
if(FORMSIM_SANITIZE OR FORMSIM_TSAN OR FORMSIM_FUZZ)
  return()
endif()
# Debian's /usr/bin/python3 (3.11), the interpreter the scripts and tests use.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the formsim package is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "formsim: pybind11 not found, the Python package is not built "
                 "(scripts/setup.sh installs pybind11-dev and python3-pybind11)")
  return()
endif()

set(FORMSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
# NO_EXTRAS: no LTO or stripping; the module is compiled as the libraries under it are.
pybind11_add_module(formsim_python NO_EXTRAS module.cpp results.cpp controllers.cpp embedding.cpp)
set_target_properties(formsim_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${FORMSIM_PYTHON_DIR}/formsim)
# formsim_io links the static libhdf5.a, which is not position independent and so cannot go
# into a shared object: the module takes io's own object files (the same code) and Debian's
# shared libhdf5 instead, the one h5py loads, so both share one HDF5 in a process.
find_library(FORMSIM_HDF5_SHARED NAMES hdf5 PATHS ${HDF5_C_LIBRARY_DIRS}
             /usr/lib/x86_64-linux-gnu/hdf5/serial NO_DEFAULT_PATH)
if(NOT FORMSIM_HDF5_SHARED)
  message(FATAL_ERROR "formsim: the Python package needs a shared libhdf5 (Debian: libhdf5-dev)")
endif()
target_sources(formsim_python PRIVATE $<TARGET_OBJECTS:formsim_io>)
target_include_directories(formsim_python PRIVATE $<TARGET_PROPERTY:formsim_io,INCLUDE_DIRECTORIES>)
# formsim.sweep runs runSweep: batch links io too, so its object files come in the same way.
target_sources(formsim_python PRIVATE $<TARGET_OBJECTS:formsim_batch>)
target_include_directories(formsim_python
                           PRIVATE $<TARGET_PROPERTY:formsim_batch,INCLUDE_DIRECTORIES>)
# CLI11: cli/numeric_option.hpp, the owner of --seed's range, is header-only.
target_link_libraries(formsim_python PRIVATE formsim::scenario formsim::sim ${FORMSIM_HDF5_SHARED}
                                             CLI11::CLI11 formsim::config Threads::Threads
                                             formsim_warnings)

set(FORMSIM_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where, under the prefix, the formsim Python package is installed")
# The formsim command's Python (python_host.cpp): loaded by the command only for a `.py` plugin,
# it starts an interpreter and imports the package it sits in. It uses formsim's headers for the
# embedding table's types only and links none of formsim's code.
add_library(formsim_python_host MODULE python_host.cpp)
set_target_properties(formsim_python_host PROPERTIES OUTPUT_NAME formsim_python_host
                      LIBRARY_OUTPUT_DIRECTORY ${FORMSIM_PYTHON_DIR}/formsim
                      CXX_VISIBILITY_PRESET hidden)
target_include_directories(formsim_python_host
                           PRIVATE $<TARGET_PROPERTY:formsim_control,INTERFACE_INCLUDE_DIRECTORIES>
                                   $<TARGET_PROPERTY:formsim_io,INCLUDE_DIRECTORIES>)
target_link_libraries(formsim_python_host PRIVATE pybind11::embed ${CMAKE_DL_LIBS} formsim_warnings)
install(TARGETS formsim_python_host LIBRARY DESTINATION ${FORMSIM_PYTHON_INSTALL_DIR}/formsim)
# Where the formsim command looks for the host (cli/python_plugins.cpp): beside the package once
# installed (relative to its own folder, bin/), else in this build tree; and the interpreter
# whose prefix the embedded Python takes.
if(TARGET formsim_cli)
  target_compile_definitions(
    formsim_cli
    PRIVATE
      FORMSIM_PYTHON_HOST_INSTALLED="../${FORMSIM_PYTHON_INSTALL_DIR}/formsim/$<TARGET_FILE_NAME:formsim_python_host>"
      FORMSIM_PYTHON_HOST_BUILT="$<TARGET_FILE:formsim_python_host>"
      FORMSIM_PYTHON_EXECUTABLE="${Python_EXECUTABLE}")
  # The formsim command's `.py` plugins need the host and the package beside it.
  add_dependencies(formsim_cli formsim_python_host formsim_python)
endif()

# The package's Python files, copied next to the extension (configure_file: a change recopies).
set(formsim_python_files __init__.py _errors.py _results.py _controller.py _yaml.py benchmark.py __init__.pyi
    py.typed)
foreach(f ${formsim_python_files})
  configure_file(formsim/${f} ${FORMSIM_PYTHON_DIR}/formsim/${f} COPYONLY)
endforeach()

install(TARGETS formsim_python LIBRARY DESTINATION ${FORMSIM_PYTHON_INSTALL_DIR}/formsim)
list(TRANSFORM formsim_python_files PREPEND formsim/)
install(FILES ${formsim_python_files} DESTINATION ${FORMSIM_PYTHON_INSTALL_DIR}/formsim)
