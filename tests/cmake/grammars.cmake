# The project's robot grammars (grammars/en-robot, grammars/es-robot): the corpora
# through the analyzer, the English/Spanish parallel meanings, adding a word by one token
# line, and a clean lint. They use the tables the build puts in build/share.
construe_add_test(test_corpus_analysis
  SOURCES test_corpus_analysis.cpp
  LIBS construe_analyzer construe_corpus)
add_dependencies(test_corpus_analysis grammar_en-robot grammar_es-robot)

construe_add_test(test_grammar
  SOURCES test_grammar_parallel.cpp test_grammar_extend.cpp
  LIBS construe_analyzer construe_corpus)
# test_grammar_extend.cpp runs build/bin/ecgc.
add_dependencies(test_grammar grammar_en-robot grammar_es-robot ecgc)
