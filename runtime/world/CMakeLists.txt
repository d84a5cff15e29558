# construe_world: the box world behind the Robot API (world.hpp). Simbody is used only in
# sim_world.cpp; every other file, and every header, is free of it.
add_library(construe_world STATIC
  geometry.cpp
  located_json.cpp
  physics.cpp
  sim_world.cpp
  spec.cpp
  world_file.cpp)
target_include_directories(construe_world PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_world
  PUBLIC construe_format construe_format nlohmann_json::nlohmann_json Boost::headers
  PRIVATE construe_warnings SimTKsimbody SimTKmath SimTKcommon)
# Debian's Simbody is built without NDEBUG and its headers change class layouts with it:
# a Simbody unit compiled with the Release flags' -DNDEBUG crashes (see docs/world.md,
# "Simbody facts"). -UNDEBUG comes after those flags on the command line;
# tests/test_world_sim.cpp ("the Simbody unit is compiled without NDEBUG") fails if it ever
# stops working.
target_compile_options(construe_world PRIVATE -UNDEBUG)
# Simbody 3.7's headers do not compile as C++20 (its index types' operator== becomes
# ambiguous with C++20's rewritten comparisons), so its one unit is C++17; the world
# headers it includes (geometry, spec, world, physics, result) stay C++17-clean.
set_source_files_properties(sim_world.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
# Boost.Geometry 1.74 includes a Boost header that is itself deprecated; the pragma message
# it prints in every build says nothing about our code.
target_compile_definitions(construe_world PRIVATE
  CONSTRUE_SOURCE_WORLDS_DIR="${CMAKE_SOURCE_DIR}/corpora/worlds" BOOST_ALLOW_DEPRECATED_HEADERS)

# The default world, beside the binaries: build/bin/ecg finds it at ../share/worlds/.
configure_file(${CMAKE_SOURCE_DIR}/corpora/worlds/default.json
               ${CONSTRUE_SHARE_DIR}/worlds/default.json COPYONLY)
