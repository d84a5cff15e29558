# The corpus tools (docs/eval.md): `ecg eval`, `ecg compare` and `ecg coverage` as
# processes (build/bin/ecg, ecgc for the tables they build), the SQLite store read through
# its C API. The compRobots test skips without ../shared; the screenshot test without
# /usr/bin/chromium.
construe_add_test(test_eval
  SOURCES test_eval.cpp test_eval_solitaire.cpp test_coverage.cpp
  LIBS SQLite::SQLite3 nlohmann_json::nlohmann_json construe_format)
add_dependencies(test_eval ecg ecgc grammar_en-robot grammar_es-robot grammar_en-solitaire
                 grammar_es-solitaire)

# Hostile use of the corpus tools: a missing or read-only store, a corpus path not in UTF-8.
construe_add_test(test_eval_hostile
  SOURCES test_eval_hostile.cpp
  LIBS construe_corpus nlohmann_json::nlohmann_json)
add_dependencies(test_eval_hostile ecg grammar_en-robot)
