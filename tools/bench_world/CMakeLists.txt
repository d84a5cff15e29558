# bench_world: how fast the box world simulates (simulated seconds per wall-clock second).
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE construe_solver construe_world construe_bench_support construe_warnings)
