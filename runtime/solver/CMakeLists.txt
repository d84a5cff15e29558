# construe_solver: n-tuple in, outcome out (docs/solver.md). No Simbody header is read
# here: the world is reached through world/world.hpp (the Robot API) only.
add_library(construe_solver STATIC
  commands.cpp
  motion.cpp
  ntuple.cpp
  outcome.cpp
  phrase.cpp
  planner.cpp
  planner_push.cpp
  push.cpp
  questions.cpp
  reference_query.cpp
  resolve.cpp
  run_loop.cpp
  solver.cpp
  spatial.cpp
  turn.cpp)
target_include_directories(construe_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_solver
  PUBLIC construe_format construe_request construe_world nlohmann_json::nlohmann_json Boost::headers
  PRIVATE construe_warnings)
