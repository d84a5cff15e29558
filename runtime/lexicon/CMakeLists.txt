add_library(construe_lexicon STATIC tokenizer.cpp lexicon.cpp)
target_include_directories(construe_lexicon PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_lexicon PUBLIC construe_table PRIVATE construe_warnings)
