# bench_analyzer: analysis time per sentence for a corpus and a table (not a test).
add_executable(bench_analyzer bench_analyzer.cpp)
target_link_libraries(bench_analyzer PRIVATE construe_analyzer construe_corpus construe_bench_support construe_warnings)
