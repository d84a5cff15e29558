add_executable(bench_specializer bench_specializer.cpp)
target_compile_definitions(bench_specializer PRIVATE CONSTRUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           CONSTRUE_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(bench_specializer PRIVATE construe_analyzer construe_specializer construe_corpus
                      construe_bench_support construe_warnings)
