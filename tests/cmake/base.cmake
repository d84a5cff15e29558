# The text stage (runtime/text): UTF-8, case folding, markup escaping, trim.
construe_add_test(test_text
  SOURCES ${CMAKE_SOURCE_DIR}/tests/test_text.cpp
  LIBS construe_text)

# The process stage (runtime/process): argument vectors, captured output, time-outs.
construe_add_test(test_process
  SOURCES ${CMAKE_SOURCE_DIR}/tests/test_process.cpp
  LIBS construe_process)
