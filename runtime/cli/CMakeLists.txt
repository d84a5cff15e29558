# The `ecg` tool. Each stage library that provides subcommands is linked when it exists.
file(GLOB ECG_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The JSON shapes of analyses and n-tuples, shared with `ecg serve`'s library.
add_library(construe_cli_common STATIC common.cpp)
target_include_directories(construe_cli_common PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_cli_common PUBLIC construe_format construe_analyzer
                      construe_specializer Boost::program_options nlohmann_json::nlohmann_json
                      PRIVATE construe_warnings)
add_executable(ecg main.cpp commands.cpp ${ECG_COMMAND_SOURCES})
target_include_directories(ecg PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
# `ecg serve` with no grammar named serves the project's own (grammars/, corpora/).
set_source_files_properties(cmd_serve.cpp PROPERTIES COMPILE_DEFINITIONS
                            CONSTRUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(ecg PRIVATE construe_format construe_warnings Boost::program_options
                      nlohmann_json::nlohmann_json)
foreach(lib construe_table construe_lexicon construe_analyzer construe_semspec
            construe_specializer construe_world construe_solver construe_dialog)
  if(TARGET ${lib})
    target_link_libraries(ecg PRIVATE ${lib})
  endif()
endforeach()
# The corpus tools (tools/ is added after runtime/, so these are linked by name).
target_link_libraries(ecg PRIVATE construe_corpus construe_store construe_eval construe_coverage
                      construe_cli_common construe_serve)
