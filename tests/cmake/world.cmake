# The box world and the problem solver (runtime/world, runtime/solver).
construe_add_test(test_world
  SOURCES test_world_file.cpp test_world_physics.cpp test_world_sim.cpp
  LIBS construe_world
  INTERNALS world)
construe_add_test(test_solver
  SOURCES test_solver_resolve.cpp test_solver_planner.cpp
          test_solver_questions.cpp test_solver_commands.cpp test_solver_dialog.cpp
          test_solver_activity.cpp
          test_reply.cpp
  LIBS construe_solver construe_reply construe_world construe_specializer
  INTERNALS solver)
# The replies are worded by the compiled grammars' reply files.
add_dependencies(test_solver grammar_en-robot grammar_es-robot)
# Runs build/bin/ecg itself, so it needs the tool built first.
construe_add_test(test_solver_cli
  SOURCES test_solver_cli.cpp
  LIBS construe_solver construe_world)
add_dependencies(test_solver_cli ecg)
# Runs build/bin/ecg under the dynamic loader's log.
construe_add_test(test_world_library
  SOURCES test_world_library.cpp
  LIBS construe_process)
add_dependencies(test_world_library ecg grammar_en-robot grammar_es-robot)
