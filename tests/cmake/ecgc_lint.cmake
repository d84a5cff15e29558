# The ecgc front end as a whole: the corpus of bad grammars in tests/lint with its golden
# diagnostics, garbage input, the ICSI grammars (skipped when ../shared is absent) and the
# ecgc binary as a process (so the tests depend on it being built).
construe_add_test(test_ecgc_lint
  SOURCES test_ecgc_lint_corpus.cpp test_ecgc_lint_icsi.cpp test_ecgc_lint_garbage.cpp
          test_ecgc_cli.cpp
  LIBS ecgc_lib nlohmann_json::nlohmann_json)
add_dependencies(test_ecgc_lint ecgc)

# Hostile grammars and builds through the ecgc binary (invalid UTF-8 in a literal, too many
# constituents, files outside the grammar's folder, link loops and FIFOs, a killed build).
construe_add_test(test_ecgc_hostile
  SOURCES test_ecgc_hostile.cpp)
add_dependencies(test_ecgc_hostile ecgc)
