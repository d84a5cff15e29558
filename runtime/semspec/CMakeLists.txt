add_library(construe_semspec STATIC semspec.cpp)
target_include_directories(construe_semspec PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_semspec PUBLIC construe_table nlohmann_json::nlohmann_json
                      PRIVATE construe_warnings)
