# The dialog session (session.cpp) and what `ecg chat` is made of beyond the command line:
# the chat loop, the HTML transcript and line reading. The task behind a dialog is an
# application (runtime/app); nothing here knows which.
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

add_library(construe_dialog STATIC session.cpp understand.cpp chat.cpp explain.cpp html.cpp line_reader.cpp)
target_include_directories(construe_dialog PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_dialog PUBLIC construe_format construe_request construe_analyzer construe_specializer construe_app construe_reply
                      PRIVATE construe_warnings construe_process construe_text PkgConfig::LIBEDIT)
