# bench_process: a whole program's wall and processor time over many runs (not a test).
add_executable(bench_process bench_process.cpp)
target_link_libraries(bench_process PRIVATE construe_process construe_bench_support construe_warnings)
