configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/io/version.hpp @ONLY)
formsim_module(io SOURCES atomic_write.cpp child_process.cpp csv.cpp file_kind.cpp h5.cpp h5_driver.cpp
               journal.cpp json_writer.cpp metric_values.cpp output_path.cpp run_file.cpp
               run_row_text.cpp sandboxed_read.cpp scene_file.cpp sweep_csv.cpp sweep_file.cpp
               DEPS formsim::sim)
target_include_directories(formsim_io PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Only io/*.cpp include <hdf5.h>: no io header names an HDF5 type, so HDF5 stays private.
# HDF5_C_LIBRARIES: the archive and the libraries it needs (hdf5::hdf5 names only the archive).
target_link_libraries(formsim_io PRIVATE ${HDF5_C_LIBRARIES})
# nlohmann::json escapes the JSON writer's strings (io/json_writer.cpp); no header names it.
target_link_libraries(formsim_io PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(formsim_io PRIVATE ${HDF5_INCLUDE_DIRS})
