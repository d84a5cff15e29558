cmake_minimum_required(VERSION 3.25)
project(construe VERSION 0.1.0 LANGUAGES CXX)

# Construe: an Embodied Construction Grammar workbench and the language front end of a
# simulated robot. See README.md for the two set-up commands and docs/ for the formats.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CONSTRUE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CONSTRUE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(CONSTRUE_TESTS "Build the Catch2 test suite" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CONSTRUE_SHARE_DIR ${CMAKE_BINARY_DIR}/share)
file(MAKE_DIRECTORY ${CONSTRUE_SHARE_DIR})

# Warnings for every target of ours, through one interface target.
add_library(construe_warnings INTERFACE)
target_compile_options(construe_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wimplicit-fallthrough
  # GCC 12 reports false -Wrestrict positives inside std::string at -O2 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(CONSTRUE_SANITIZE)
  # -O1 (after the build type's level, so it wins) is what ASan's authors recommend; it
  # compiles in 57% of the time of -O3 with sanitizers, which keeps the sanitized suite
  # within CI's budget. -g1 gives the reports file:line for little cost.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  # GCC warns of "maybe uninitialized" values inside libstdc++ and Boost once ASan
  # instruments them (std::regex, Beast's parser): noise only. After -Wall, so it holds.
  target_compile_options(construe_warnings INTERFACE
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(UTF8PROC REQUIRED IMPORTED_TARGET libutf8proc)

# Where the public ICSI grammars live for compatibility tests (never copied here).
set(CONSTRUE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding ecg-grammars/ and docs/ beside the repository")

add_subdirectory(ecgc)
add_subdirectory(runtime)
add_subdirectory(apps)
add_subdirectory(grammars)
add_subdirectory(tools)

if(CONSTRUE_TESTS)
  find_package(Catch2 2 CONFIG REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
