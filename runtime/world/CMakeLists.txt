# construe_world: the box world behind the Robot API (world.hpp). Simbody is used only in
# simbody_world.cpp, which is the world library construe_world_simbody (a module that
# SimWorld loads on first use: a program that never simulates never loads Simbody); every
# other file, and every header, is free of it.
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
  PRIVATE construe_warnings ${CMAKE_DL_LIBS})
# Boost.Geometry 1.74 includes a Boost header that is itself deprecated; the pragma message
# it prints in every build says nothing about our code. Boost.DLL speaks std::filesystem.
target_compile_definitions(construe_world PRIVATE
  CONSTRUE_SOURCE_WORLDS_DIR="${CMAKE_SOURCE_DIR}/corpora/worlds" BOOST_ALLOW_DEPRECATED_HEADERS
  BOOST_DLL_USE_STD_FS CONSTRUE_WORLD_LIBRARY="$<TARGET_FILE:construe_world_simbody>")

# The world library: the Simbody unit with the force model it calls, exporting only the two
# entry points of simbody_world.hpp. Whatever links construe_world gets it built first.
add_library(construe_world_simbody MODULE simbody_world.cpp physics.cpp geometry.cpp spec.cpp)
target_include_directories(construe_world_simbody PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_world_simbody
  PRIVATE construe_format nlohmann_json::nlohmann_json Boost::headers construe_warnings
  SimTKsimbody SimTKmath SimTKcommon)
set_target_properties(construe_world_simbody PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(construe_world_simbody PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
if(NOT CONSTRUE_SANITIZE)
  target_link_options(construe_world_simbody PRIVATE -Wl,--no-undefined)
endif()
add_dependencies(construe_world construe_world_simbody)
# Debian's Simbody is built without NDEBUG and its headers change class layouts with it:
# a Simbody unit compiled with the Release flags' -DNDEBUG crashes (see docs/world.md,
# "Simbody facts"). -UNDEBUG comes after those flags on the command line;
# tests/test_world_sim.cpp ("the Simbody unit is compiled without NDEBUG") fails if it ever
# stops working.
# Simbody 3.7's headers do not compile as C++20 (its index types' operator== becomes
# ambiguous with C++20's rewritten comparisons), so its one unit is C++17; the world
# headers it includes (geometry, spec, world, physics, result) stay C++17-clean.
set_source_files_properties(simbody_world.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17;-UNDEBUG")

# The default world, beside the binaries: build/bin/ecg finds it at ../share/worlds/.
configure_file(${CMAKE_SOURCE_DIR}/corpora/worlds/default.json
               ${CONSTRUE_SHARE_DIR}/worlds/default.json COPYONLY)
