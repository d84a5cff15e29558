# The construction table: lowering and writer (ecgc), the validated loader
# (runtime/table), `ecgc build` and `ecgc dump`. The ICSI grammar tests skip when
# ../shared is absent; the project's grammars are included when they exist.
set(TABLE_TEST_DEFINES ECGC_PATH="$<TARGET_FILE:ecgc>")

construe_add_test(test_table
  SOURCES test_table_roundtrip.cpp test_table_build.cpp test_table_errors.cpp test_table_dump.cpp
  LIBS ecgc_verify construe_table)
target_compile_definitions(test_table PRIVATE ${TABLE_TEST_DEFINES})
add_dependencies(test_table ecgc)

# Corrupts a small table every way it can (one byte at a time, every length). Checked
# spans: an index past a span's end fails loudly even where ASan would see valid memory.
construe_add_test(test_table_corruption
  SOURCES test_table_corruption.cpp ${CMAKE_SOURCE_DIR}/tools/fuzz/table_exercise.cpp
  LIBS ecgc_verify construe_table)
target_include_directories(test_table_corruption PRIVATE ${CMAKE_SOURCE_DIR}/tools/fuzz)
target_compile_definitions(test_table_corruption PRIVATE ${TABLE_TEST_DEFINES} _GLIBCXX_ASSERTIONS)

# Hostile table files through the loader and the tools: the compRobots table with any byte
# changed (when ../shared is there), a FIFO, a sparse file over the size limit.
construe_add_test(test_table_hostile
  SOURCES test_table_hostile.cpp
  LIBS ecgc_lib construe_table)
add_dependencies(test_table_hostile ecg ecgc)
if(TARGET analyzer_test_tables)
  add_dependencies(test_table_hostile analyzer_test_tables)
endif()

# The n-tuple template records of a small table (the tiny grammar with tiny.templates) cut
# short, out of range, self-containing, and changed one byte at a time; checked spans.
construe_add_test(test_table_hostile_templates
  SOURCES test_table_hostile_templates.cpp ${CMAKE_SOURCE_DIR}/tools/fuzz/table_exercise.cpp
  LIBS ecgc_lib construe_table construe_specializer construe_analyzer)
target_include_directories(test_table_hostile_templates PRIVATE ${CMAKE_SOURCE_DIR}/tools/fuzz)
target_compile_definitions(test_table_hostile_templates PRIVATE ${TABLE_TEST_DEFINES}
                           _GLIBCXX_ASSERTIONS)
