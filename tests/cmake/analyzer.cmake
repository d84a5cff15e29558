# The analyzer (runtime/lexicon, runtime/analyzer): differential tests against the
# reference analyzer, the golden ICSI comparison, hostile input and `ecg analyze`.
#
# The ICSI compRobots grammar is compiled once by the build into build/tests/compRobots.ecgt
# (never copied into the repository); without ../shared the tests that need it skip.
set(CONSTRUE_COMP_ROBOTS_PREFS ${CONSTRUE_SHARED_DIR}/ecg-grammars/compRobots.prefs)
set(CONSTRUE_COMP_ROBOTS_TABLE ${CMAKE_BINARY_DIR}/tests/compRobots.ecgt)
if(EXISTS ${CONSTRUE_COMP_ROBOTS_PREFS})
  file(GLOB_RECURSE comp_robots_sources CONFIGURE_DEPENDS
       ${CONSTRUE_SHARED_DIR}/ecg-grammars/compRobots/* ${CONSTRUE_SHARED_DIR}/ecg-grammars/core/*
       ${CONSTRUE_SHARED_DIR}/ecg-grammars/research/*)
  add_custom_command(
    OUTPUT ${CONSTRUE_COMP_ROBOTS_TABLE}
    COMMAND ecgc build ${CONSTRUE_COMP_ROBOTS_PREFS} -o ${CONSTRUE_COMP_ROBOTS_TABLE} -w
    DEPENDS ecgc ${CONSTRUE_COMP_ROBOTS_PREFS} ${comp_robots_sources}
    COMMENT "ecgc build compRobots (for the analyzer tests)"
    VERBATIM)
  add_custom_target(analyzer_test_tables DEPENDS ${CONSTRUE_COMP_ROBOTS_TABLE})
else()
  add_custom_target(analyzer_test_tables)
endif()

construe_add_test(test_analyzer_reference
  SOURCES test_analyzer_reference.cpp
  LIBS construe_reference construe_corpus)
construe_add_test(test_analyzer_icsi
  SOURCES test_analyzer_icsi.cpp
  LIBS construe_reference construe_corpus)
construe_add_test(test_analyzer_limits
  SOURCES test_analyzer_limits.cpp
  LIBS construe_analyzer)
# Runs build/bin/ecg itself, so it needs the tool built first.
construe_add_test(test_analyzer_cli
  SOURCES test_analyzer_cli.cpp
  LIBS construe_analyzer nlohmann_json::nlohmann_json)
add_dependencies(test_analyzer_cli ecg)
foreach(t test_analyzer_reference test_analyzer_icsi test_analyzer_limits test_analyzer_cli)
  add_dependencies(${t} analyzer_test_tables)
endforeach()
# The project's grammars join the differential tests when they are built.
foreach(g en-robot es-robot)
  if(TARGET grammar_${g})
    add_dependencies(test_analyzer_reference grammar_${g})
  endif()
endforeach()

# The libFuzzer targets (fuzz_table, fuzz_analyzer) live in tools/fuzz (docs/fuzzing.md).
