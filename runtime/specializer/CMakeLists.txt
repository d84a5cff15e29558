add_library(construe_specializer STATIC specializer.cpp discourse.cpp)
target_include_directories(construe_specializer PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_specializer PUBLIC construe_table construe_semspec
                      nlohmann_json::nlohmann_json PRIVATE construe_warnings)
