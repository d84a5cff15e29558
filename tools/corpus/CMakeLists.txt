# Corpus files (docs/corpus.md): reading them and checking SemSpec facts.
add_library(construe_corpus STATIC corpus.cpp)
target_include_directories(construe_corpus PUBLIC ${CMAKE_SOURCE_DIR}/tools ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_corpus PUBLIC construe_semspec PRIVATE construe_warnings)
