# The page's files, in the order the page loads its scripts (each defines part of FV).
set(FORMSIM_VIEW_SCRIPTS decode.js camera.js timeline.js dom.js plots.js world.js side.js sweep.js
    replay.js sweep_page.js main.js)
set(web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/style.css)
foreach(s ${FORMSIM_VIEW_SCRIPTS})
  list(APPEND web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/${s})
endforeach()
# The list travels as one argument with "|" between the files (";" would split the command).
string(REPLACE ";" "|" web_files_arg "${web_files}")
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp)
add_custom_command(
  OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${assets_cpp}" "-DFILES=${web_files_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the view page's code" VERBATIM)
string(REPLACE ";" "," scripts_csv "${FORMSIM_VIEW_SCRIPTS}")
formsim_module(view SOURCES json_writer.cpp pack.cpp page.cpp ${assets_cpp}
               DEPS formsim::io)
target_compile_definitions(formsim_view PRIVATE FORMSIM_VIEW_SCRIPTS="${scripts_csv}")
