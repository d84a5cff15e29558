# Corpus files (docs/corpus.md): reading them and checking SemSpec facts.
add_library(construe_corpus STATIC corpus.cpp)
target_include_directories(construe_corpus PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_corpus PUBLIC construe_format construe_semspec PRIVATE construe_text
                      construe_warnings)
