add_library(construe_analyzer STATIC fs.cpp chart.cpp derive.cpp grammar_index.cpp analyzer.cpp
            analysis_json.cpp)
target_include_directories(construe_analyzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_analyzer PUBLIC construe_format construe_table construe_lexicon construe_semspec
                      PRIVATE construe_warnings)
# The exhaustive reference analyzer, for differential tests only (reference.hpp).
add_library(construe_reference STATIC reference.cpp)
target_link_libraries(construe_reference PUBLIC construe_analyzer PRIVATE construe_warnings)
