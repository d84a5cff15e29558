# The result store of `ecg eval` (docs/eval.md): runs, items and per-stage results in
# SQLite, through its C API and a thin wrapper.
add_library(construe_store STATIC sqlite.cpp store.cpp store_read.cpp)
target_include_directories(construe_store PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(construe_store PUBLIC SQLite::SQLite3 construe_format PRIVATE nlohmann_json::nlohmann_json construe_warnings)
