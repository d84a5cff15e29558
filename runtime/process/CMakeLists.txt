# Starting other programs from argument vectors (Boost.Process): Graphviz for pictures,
# ecgc for rebuilding a served grammar, the binaries under test.
add_library(construe_process STATIC process.cpp)
target_include_directories(construe_process PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_process PUBLIC construe_format Boost::headers
                      PRIVATE construe_warnings Boost::filesystem Threads::Threads)
