# ecgc: the offline ECG compiler. Library (front end, resolution, checks, lowering, writer)
# plus the `ecgc` command-line tool.
file(GLOB ECGC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ecgc_lib STATIC ${ECGC_SOURCES})
target_include_directories(ecgc_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ecgc_lib PUBLIC construe_format construe_text nlohmann_json::nlohmann_json
                      PRIVATE construe_warnings)

add_subdirectory(verify)

file(GLOB ECGC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(ecgc ${ECGC_CLI_SOURCES})
target_link_libraries(ecgc PRIVATE ecgc_lib ecgc_verify construe_options construe_warnings
                      Boost::program_options)
