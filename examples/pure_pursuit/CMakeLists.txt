# A controller plugin built against an installed formsim:
#   cmake -S examples/pure_pursuit -B build-plugin -DCMAKE_PREFIX_PATH=<formsim prefix>
#   cmake --build build-plugin
cmake_minimum_required(VERSION 3.25)
project(pure_pursuit_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(formsim REQUIRED)
add_library(pure_pursuit MODULE pure_pursuit.cpp)
target_link_libraries(pure_pursuit PRIVATE formsim::plugin)
set_target_properties(pure_pursuit PROPERTIES PREFIX "")  # pure_pursuit.so
target_compile_options(pure_pursuit PRIVATE -Wall -Wextra -Wpedantic -Werror -ffp-contract=off)
