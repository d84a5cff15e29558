# construe_reply: outcomes into words, from the table's reply section (docs/replies.md).
add_library(construe_reply STATIC render.cpp replies.cpp)
target_include_directories(construe_reply PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_reply PUBLIC construe_solver construe_table PRIVATE construe_warnings)
