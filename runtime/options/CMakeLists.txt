# Command-line parsing shared by the ecgc and ecg subcommands (Boost.program_options).
add_library(construe_options STATIC options.cpp)
target_include_directories(construe_options PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_options PUBLIC construe_format Boost::program_options
                      PRIVATE construe_warnings)
