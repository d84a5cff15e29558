# The ecgc front end as a whole: the corpus of bad grammars in tests/lint with its golden
# diagnostics, garbage input, the ICSI grammars (skipped when ../shared is absent) and the
# ecgc binary as a process (so the tests depend on it being built).
construe_add_test(test_ecgc_lint
  SOURCES test_ecgc_lint_corpus.cpp test_ecgc_lint_icsi.cpp test_ecgc_lint_garbage.cpp
          test_ecgc_cli.cpp
  LIBS ecgc_lib nlohmann_json::nlohmann_json)
add_dependencies(test_ecgc_lint ecgc)
