# The project's grammars (grammars/en-robot, es-robot, en-solitaire, es-solitaire): the corpora
# through the analyzer, the English/Spanish parallel meanings, adding a word by one token
# line, a clean lint, and the general package they import (grammars/en-general,
# es-general, general). They use the tables the build puts in build/share.
construe_add_test(test_corpus_analysis
  SOURCES test_corpus_analysis.cpp
  LIBS construe_analyzer construe_corpus)
add_dependencies(test_corpus_analysis grammar_en-robot grammar_es-robot grammar_en-solitaire grammar_es-solitaire)

construe_add_test(test_grammar
  SOURCES test_grammar_parallel.cpp test_grammar_extend.cpp test_grammar_package.cpp
  LIBS construe_analyzer construe_corpus ecgc_lib)
# test_grammar_extend.cpp runs build/bin/ecgc.
add_dependencies(test_grammar grammar_en-robot grammar_es-robot grammar_en-solitaire grammar_es-solitaire ecgc)
