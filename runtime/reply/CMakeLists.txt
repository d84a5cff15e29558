# construe_reply: outcomes into words, from the table's reply section (docs/replies.md).
add_library(construe_reply STATIC render.cpp replies.cpp)
target_include_directories(construe_reply PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_reply PUBLIC construe_format construe_solver construe_table
                      PRIVATE construe_warnings)
