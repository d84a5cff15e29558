add_library(construe_table STATIC table.cpp table_validate.cpp)
target_include_directories(construe_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_table PUBLIC construe_format construe_format Boost::headers PRIVATE construe_warnings)
