# The dialog session (session.cpp) and what `ecg chat` is made of beyond the command line:
# the chat loop, the recording world, pictures, the HTML transcript and line reading.
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

add_library(construe_dialog STATIC session.cpp understand.cpp chat.cpp explain.cpp html.cpp line_reader.cpp
                                   recorder.cpp scene_svg.cpp)
target_include_directories(construe_dialog PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_dialog PUBLIC construe_format construe_request construe_analyzer construe_specializer construe_solver construe_reply
                      construe_world PRIVATE construe_warnings construe_process PkgConfig::LIBEDIT)
