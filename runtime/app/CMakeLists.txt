# construe_app: what a task provides to the dialog engine (construe/app/application.hpp).
add_library(construe_app STATIC application.cpp)
target_include_directories(construe_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_app PUBLIC construe_format construe_request construe_reply
                      construe_solver construe_specializer nlohmann_json::nlohmann_json
                      PRIVATE construe_warnings)
