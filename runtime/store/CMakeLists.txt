# The result store of `ecg eval` (docs/eval.md): runs, items and per-stage results in
# SQLite, through its C API and a thin wrapper.
add_library(construe_store STATIC sqlite.cpp store.cpp store_read.cpp)
target_include_directories(construe_store PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_store PUBLIC construe_format SQLite::SQLite3 PRIVATE nlohmann_json::nlohmann_json construe_warnings)
