# Run-time libraries, one folder per stage (see docs/architecture.md in shared/ and README.md).
# A stage's folder holds its public header(s) and sources; include paths are rooted here, so
# code writes #include "table/table.hpp". The table format header lives in include/construe.

add_library(construe_format INTERFACE)
target_include_directories(construe_format INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(construe_format INTERFACE PkgConfig::XXHASH)

foreach(stage support table lexicon analyzer semspec specializer world solver dialog serve)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

add_subdirectory(cli)
