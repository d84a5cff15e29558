# What every benchmark prints: quantiles of repeated timings, computed one way.
add_library(construe_bench_support INTERFACE)
target_include_directories(construe_bench_support INTERFACE include)
