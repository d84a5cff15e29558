# Catch2 (v2, Debian's catch2 package) through CTest: `ctest` runs everything.
# Each module registers its test executables in tests/cmake/<module>.cmake with
# construe_add_test(); test sources are tests/test_<module>*.cpp.

# Tests find the ICSI grammars here and skip with a message where the folder is absent.
set(CONSTRUE_TEST_DEFINES
    CONSTRUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CONSTRUE_SHARED_DIR="${CONSTRUE_SHARED_DIR}"
    CONSTRUE_BINARY_DIR="${CMAKE_BINARY_DIR}")

# INTERNALS names the runtime stages whose private headers the test reaches into (white-box
# tests of a stage's parts); nothing else sees those headers.
function(construe_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;INTERNALS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  foreach(stage ${T_INTERNALS})
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/runtime/${stage})
  endforeach()
  target_compile_definitions(${name} PRIVATE ${CONSTRUE_TEST_DEFINES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain construe_warnings
                        construe_test_process ${T_LIBS})
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                       PROPERTIES ENVIRONMENT "CONSTRUE_BUILD_DIR=${CMAKE_BINARY_DIR}")
endfunction()

# Running binaries under test (tests/support/process.hpp), linked into every test.
add_library(construe_test_process STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/process.cpp)
target_include_directories(construe_test_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(construe_test_process PUBLIC ${CONSTRUE_TEST_DEFINES})
target_link_libraries(construe_test_process PUBLIC construe_process Catch2::Catch2
                      Boost::filesystem PRIVATE construe_warnings Boost::program_options)

# Helpers shared by the tests (tests/support): building tables in memory, JSON Schema checks.
add_library(construe_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/json_schema.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/support/tables.cpp)
target_include_directories(construe_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(construe_test_support PUBLIC ${CONSTRUE_TEST_DEFINES})
target_link_libraries(construe_test_support PUBLIC ecgc_lib construe_table nlohmann_json::nlohmann_json)

file(GLOB CONSTRUE_TEST_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
list(SORT CONSTRUE_TEST_MODULES)
foreach(module ${CONSTRUE_TEST_MODULES})
  include(${module})
endforeach()
