# `ecg coverage` (docs/eval.md): which parts of a grammar a corpus uses, which are
# dead, and how well each sentence is covered; as text and as a self-contained HTML report.
add_library(construe_coverage STATIC coverage.cpp report_text.cpp report_html.cpp)
target_include_directories(construe_coverage PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_coverage PUBLIC construe_format construe_analyzer construe_table PRIVATE construe_warnings)
