# construe_request: the typed, versioned request (the n-tuple) that crosses the stages after
# the language front end, with its one reader and one writer of the JSON form.
add_library(construe_request STATIC from_json.cpp to_json.cpp)
target_include_directories(construe_request PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_request PUBLIC construe_format nlohmann_json::nlohmann_json
                      Boost::headers PRIVATE construe_warnings)
