add_library(construe_specializer STATIC specializer.cpp discourse.cpp)
target_include_directories(construe_specializer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_specializer PUBLIC construe_format construe_request construe_table construe_semspec
                      nlohmann_json::nlohmann_json PRIVATE construe_warnings)
