# The language server (ecgc/lsp, `ecgc lsp`): unit tests of its pieces in process, and
# scripted protocol sessions with `ecgc lsp` as a process over stdio (so the tests depend on
# the binary being built). The ICSI session skips without ../shared.
construe_add_test(test_lsp
  SOURCES test_lsp_protocol.cpp test_lsp_hostile.cpp test_lsp_units.cpp
  LIBS ecgc_lsp nlohmann_json::nlohmann_json)
add_dependencies(test_lsp ecgc)
