add_library(construe_table STATIC table.cpp table_validate.cpp)
target_include_directories(construe_table PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(construe_table PUBLIC construe_format Boost::headers PRIVATE construe_warnings)
