# The `ecg` tool. Each stage library that provides subcommands is linked when it exists.
file(GLOB ECG_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(ecg main.cpp commands.cpp common.cpp ${ECG_COMMAND_SOURCES})
target_include_directories(ecg PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(ecg PRIVATE construe_format construe_warnings Boost::program_options
                      nlohmann_json::nlohmann_json)
foreach(lib construe_table construe_lexicon construe_analyzer construe_semspec
            construe_specializer construe_world construe_solver construe_dialog)
  if(TARGET ${lib})
    target_link_libraries(ecg PRIVATE ${lib})
  endif()
endforeach()
# The corpus tools (tools/ is added after runtime/, so these are linked by name).
target_link_libraries(ecg PRIVATE construe_corpus construe_store construe_eval construe_coverage)
