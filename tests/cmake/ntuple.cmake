construe_add_test(test_ntuple_golden
  SOURCES ${CMAKE_SOURCE_DIR}/tests/test_ntuple_golden.cpp
  LIBS construe_test_support construe_specializer construe_analyzer)
# The golden test reads the tables the build installs.
add_dependencies(test_ntuple_golden grammar_en-robot grammar_es-robot)

construe_add_test(test_ntuple_schema
  SOURCES ${CMAKE_SOURCE_DIR}/tests/test_ntuple_schema.cpp
  LIBS construe_test_support construe_specializer construe_analyzer construe_corpus)
add_dependencies(test_ntuple_schema grammar_en-robot grammar_es-robot grammar_en-solitaire
                 grammar_es-solitaire)

# The card game's English and Spanish requests that mean the same give one n-tuple.
construe_add_test(test_ntuple_solitaire_pairs
  SOURCES ${CMAKE_SOURCE_DIR}/tests/test_ntuple_solitaire_pairs.cpp
  LIBS construe_specializer construe_analyzer)
add_dependencies(test_ntuple_solitaire_pairs grammar_en-solitaire grammar_es-solitaire)
