# Run-time libraries, one folder per stage (docs/architecture.md). A stage's public headers
# are in include/construe/<stage>/ (included as "construe/<stage>/name.hpp"); its sources and
# private headers are in <stage>/, on no other target's include path. The table format that
# ecgc writes and the runtime reads is include/construe/table_format.hpp.

add_library(construe_format INTERFACE)
target_include_directories(construe_format INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(construe_format INTERFACE PkgConfig::XXHASH)

# The build's revision for the run store (`ecg eval`), read once at configure time; git runs
# from an argument list, never through a shell.
find_package(Git QUIET)
set(CONSTRUE_BUILD_REVISION "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE CONSTRUE_BUILD_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE git_result)
  if(NOT git_result EQUAL 0)
    set(CONSTRUE_BUILD_REVISION "")
  endif()
endif()
configure_file(include/construe/build_info.hpp.in
               ${CMAKE_BINARY_DIR}/generated/construe/build_info.hpp @ONLY)
target_include_directories(construe_format INTERFACE ${CMAKE_BINARY_DIR}/generated)

# Lower stages first; a stage links only stages above it in this list.
set(CONSTRUE_STAGES text request process options table lexicon semspec analyzer specializer world solver reply app
    dialog corpus store eval coverage serve)
foreach(stage ${CONSTRUE_STAGES})
  add_subdirectory(${stage})
endforeach()

add_subdirectory(cli)
