# `ecg eval` (docs/eval.md): corpus items end to end, checked stage by stage, in parallel;
# snapshot mode; the summary.
add_library(construe_eval STATIC check.cpp compare.cpp runner.cpp snapshot.cpp summary.cpp)
target_include_directories(construe_eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_eval PUBLIC construe_format construe_corpus construe_store construe_analyzer construe_dialog construe_robot_app
                      construe_world construe_solver construe_specializer nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE construe_warnings)
