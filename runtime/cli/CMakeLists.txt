# The `ecg` tool: one cmd_<name>.cpp per subcommand over the stage libraries.
add_executable(ecg main.cpp commands.cpp common.cpp
  cmd_analyze.cpp cmd_chat.cpp cmd_compare.cpp cmd_coverage.cpp cmd_eval.cpp cmd_ntuple.cpp
  cmd_run.cpp cmd_serve.cpp cmd_version.cpp tasks.cpp)
target_link_libraries(ecg PRIVATE construe_format construe_warnings Boost::program_options
  nlohmann_json::nlohmann_json construe_table construe_lexicon construe_analyzer
  construe_semspec construe_specializer construe_world construe_solver construe_app construe_dialog
  construe_robot_app construe_solitaire_app
  construe_corpus construe_store construe_eval construe_coverage construe_options
  construe_serve)
# `ecg serve` with no grammar named serves the project's own (grammars/, corpora/).
set_source_files_properties(cmd_serve.cpp PROPERTIES COMPILE_DEFINITIONS
                            CONSTRUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
