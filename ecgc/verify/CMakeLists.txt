# The table comparison behind `ecgc build --verify` and the round-trip tests: the only
# code that sees both the compiler's grammar and the runtime's table.
add_library(ecgc_verify STATIC verify.cpp)
target_include_directories(ecgc_verify PUBLIC ${CMAKE_SOURCE_DIR}/ecgc)
target_link_libraries(ecgc_verify PUBLIC ecgc_lib construe_table PRIVATE construe_warnings)
