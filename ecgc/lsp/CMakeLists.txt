# The language server (`ecgc lsp`): JSON-RPC over stdio on top of the compiler library.
file(GLOB ECGC_LSP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ecgc_lsp STATIC ${ECGC_LSP_SOURCES})
target_include_directories(ecgc_lsp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ecgc_lsp PUBLIC ecgc_lib nlohmann_json::nlohmann_json PRIVATE construe_warnings)
