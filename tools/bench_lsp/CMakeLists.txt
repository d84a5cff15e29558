# bench_lsp: the language server's time from an edit of one file to its diagnostics
# (re-parse that file, resolve, check, index) on a grammar project. Not a test: it prints
# figures (docs/editor.md, "Speed").
add_executable(bench_lsp bench_lsp.cpp)
target_link_libraries(bench_lsp PRIVATE ecgc_lsp construe_bench_support construe_warnings)
target_compile_definitions(bench_lsp PRIVATE CONSTRUE_SHARED_DIR="${CONSTRUE_SHARED_DIR}")
