configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/io/version.hpp @ONLY)
formsim_module(io SOURCES h5.cpp run_file.cpp DEPS formsim::sim hdf5::hdf5)
target_include_directories(formsim_io PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(formsim_io PUBLIC ${HDF5_INCLUDE_DIRS})
