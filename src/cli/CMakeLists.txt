add_library(formsim_cli STATIC commands.cpp batch_commands.cpp list_command.cpp regress_command.cpp
            generate_command.cpp heap.cpp numeric_option.cpp interrupt.cpp view_command.cpp python_plugins.cpp)
target_include_directories(formsim_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formsim_cli PUBLIC formsim::scenario formsim::io formsim::sim formsim::batch formsim::view CLI11::CLI11
                      PRIVATE formsim_warnings ${CMAKE_DL_LIBS})
add_executable(formsim main.cpp)
target_link_libraries(formsim PRIVATE formsim_cli formsim_warnings)
install(TARGETS formsim RUNTIME DESTINATION bin)
# Plugins resolve formsim's symbols (ParamSpec, Path, ...) from the executable that loads them.
set_target_properties(formsim PROPERTIES ENABLE_EXPORTS ON)
