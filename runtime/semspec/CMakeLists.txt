add_library(construe_semspec STATIC semspec.cpp)
target_include_directories(construe_semspec PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_semspec PUBLIC construe_format construe_table nlohmann_json::nlohmann_json
                      PRIVATE construe_warnings)
