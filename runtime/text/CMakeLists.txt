# Text: UTF-8, case folding (utf8proc), markup escaping, trimming. The lowest stage, shared
# by ecgc and every runtime stage that reads or writes text.
add_library(construe_text STATIC utf8.cpp markup.cpp strings.cpp)
target_include_directories(construe_text PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_text PUBLIC construe_format PRIVATE construe_warnings
                      PkgConfig::UTF8PROC)
