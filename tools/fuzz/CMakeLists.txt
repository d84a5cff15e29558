# libFuzzer targets (docs/fuzzing.md), built only with -DCONSTRUE_FUZZ=ON and clang:
#   fuzz_table     bytes -> Table::from_bytes (checksum and size fixed up) -> every accessor
#   fuzz_analyzer  bytes as an utterance -> Analyzer on a table built at start-up
# The code under test gets coverage instrumentation and ASan/UBSan; a fuzz build folder is
# for these targets only (other executables there would lack the fuzzer runtime).
if(NOT CONSTRUE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "CONSTRUE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): fuzz targets skipped")
  return()
endif()

set(CONSTRUE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
foreach(lib construe_table construe_lexicon construe_semspec construe_analyzer)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${CONSTRUE_FUZZ_SANITIZERS})
endforeach()

function(construe_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${CONSTRUE_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE construe_warnings)
endfunction()

construe_fuzzer(fuzz_table fuzz_table.cpp table_exercise.cpp)
target_link_libraries(fuzz_table PRIVATE construe_table)

construe_fuzzer(fuzz_analyzer fuzz_analyzer.cpp)
target_link_libraries(fuzz_analyzer PRIVATE construe_analyzer ecgc_lib)
target_compile_definitions(fuzz_analyzer PRIVATE
  CONSTRUE_FUZZ_SEED_PREFS="${CMAKE_SOURCE_DIR}/tests/data/table/tiny/tiny.prefs")
