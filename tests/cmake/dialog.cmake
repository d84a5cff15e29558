# The dialog loop and `ecg chat` (runtime/dialog, runtime/cli/cmd_chat.cpp), with the robot's
# pictures (apps/robot). The in-process tests open the default tables the build puts in
# build/share; test_dialog_cli runs build/bin/ecg itself.
construe_add_test(test_dialog
  SOURCES test_robot_scene.cpp test_dialog_chat.cpp
  LIBS construe_dialog construe_robot_app construe_world
  INTERNALS dialog)
add_dependencies(test_dialog grammar_en-robot grammar_es-robot)
construe_add_test(test_dialog_cli
  SOURCES test_dialog_cli.cpp test_dialog_pipeline.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_dialog_cli ecg grammar_en-robot grammar_es-robot)

# The interactive mode on a real terminal: tools/tmux_chat_check.sh drives `ecg chat` in
# tmux (typing, the reply, history recall with the up arrow); it exits 77 without tmux.
add_test(NAME dialog_tmux_chat
         COMMAND ${CMAKE_SOURCE_DIR}/tools/tmux_chat_check.sh ${CMAKE_BINARY_DIR}/bin/ecg)
set_tests_properties(dialog_tmux_chat PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# Hostile use of the dialog: the timeout answered in words, unwritable --html/--svg targets,
# control characters in a script (in process and through build/bin/ecg).
construe_add_test(test_dialog_hostile
  SOURCES test_dialog_hostile.cpp
  LIBS construe_dialog construe_robot_app construe_world)
add_dependencies(test_dialog_hostile ecg grammar_en-robot)
