# bench_table: `ecgc build` time and table size for a prefs file, and Table::open time
# (warm and cold). Not a test: it prints figures (docs/table-format.md, "Performance").
add_executable(bench_table bench_table.cpp)
target_link_libraries(bench_table PRIVATE construe_table construe_process construe_bench_support construe_warnings)
target_compile_definitions(bench_table PRIVATE
  CONSTRUE_SHARED_DIR="${CONSTRUE_SHARED_DIR}" ECGC_PATH="$<TARGET_FILE:ecgc>")
add_dependencies(bench_table ecgc)
