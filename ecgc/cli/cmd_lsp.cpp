// lsp: the language server over stdin and stdout (docs/editor.md).
#include <iostream>
#include <string_view>

#include "commands.hpp"
#include "server.hpp"

namespace ecgc::cli {

int run_lsp(Args args) {
  for (std::string_view a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << "ecgc lsp [--stdio]\n\nA Language Server Protocol server for ECG grammar "
                   "projects, over stdin and stdout.\nEditors start it (docs/editor.md); a "
                   "file's project is the nearest .prefs file\nincluding it, or the one named "
                   "by the client's initializationOptions {\"prefs\": PATH}.\n";
      return 0;
    }
    if (a != "--stdio") {
      std::cerr << "ecgc lsp: unknown option '" << a << "'\n";
      return 2;
    }
  }
  std::ios::sync_with_stdio(false);
  return lsp::serve(std::cin, std::cout, std::cerr);
}

}  // namespace ecgc::cli
