construe_add_test(test_specializer
  SOURCES ${CMAKE_SOURCE_DIR}/tests/test_specializer.cpp ${CMAKE_SOURCE_DIR}/tests/test_discourse.cpp
          ${CMAKE_SOURCE_DIR}/tests/test_discourse_typed.cpp
  LIBS construe_test_support construe_specializer construe_analyzer)
