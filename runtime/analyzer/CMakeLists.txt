add_library(construe_analyzer STATIC fs.cpp chart.cpp derive.cpp analyzer.cpp)
target_include_directories(construe_analyzer PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_analyzer PUBLIC construe_table construe_lexicon construe_semspec
                      PRIVATE construe_warnings)
