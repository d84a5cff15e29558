# Benchmarks, corpus tools and visualisation helpers; one folder each.
file(GLOB CONSTRUE_TOOL_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT CONSTRUE_TOOL_DIRS)
foreach(dir ${CONSTRUE_TOOL_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
