# The language server (ecgc/lsp, `ecgc lsp`): unit tests of its pieces in process, scripted
# protocol sessions with `ecgc lsp` as a process over stdio, and headless Neovim as a real
# client (tests/lsp_neovim.lua). They run the binary, so they depend on it being built. The
# ICSI session skips without ../shared, the Neovim one without nvim.
construe_add_test(test_lsp
  SOURCES test_lsp_protocol.cpp test_lsp_hostile.cpp test_lsp_units.cpp test_lsp_neovim.cpp
          test_lsp_editors.cpp
  LIBS ecgc_lsp nlohmann_json::nlohmann_json)
add_dependencies(test_lsp ecgc)
