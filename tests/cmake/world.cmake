# The box world and the problem solver (runtime/world, runtime/solver; issue 7).
construe_add_test(test_world
  SOURCES test_world_file.cpp test_world_physics.cpp test_world_sim.cpp
  LIBS construe_world)
