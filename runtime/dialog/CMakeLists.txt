add_library(construe_dialog STATIC session.cpp)
target_include_directories(construe_dialog PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_dialog PUBLIC construe_analyzer construe_specializer construe_solver
                      construe_world PRIVATE construe_warnings)
