# Development programs: benchmarks and fuzz targets (set-up scripts sit beside them). Nothing
# here is shipped; nothing in runtime/ or ecgc/ depends on this folder.
add_subdirectory(bench_support)
foreach(dir bench_analyzer bench_lsp bench_process bench_solitaire bench_specializer bench_table
            bench_world fuzz)
  add_subdirectory(${dir})
endforeach()
