# bench_solitaire: the cost of the Klondike game model's operations a dialog turn uses.
add_executable(bench_solitaire bench_solitaire.cpp)
target_link_libraries(bench_solitaire PRIVATE construe_solitaire construe_bench_support construe_warnings)
