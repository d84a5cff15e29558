// `ecgc`: the offline ECG compiler. Subcommands: lint, check-file, stats, build, dump, checks,
// lsp.
// Exit status: 0 no errors, 1 errors in the input, 2 unusable arguments or unreadable files.
#include <cstring>
#include <iostream>
#include <string_view>

#include "commands.hpp"

namespace {

void usage(std::ostream& out) {
  out << "usage: ecgc COMMAND [OPTIONS]\n\n"
         "commands:\n"
         "  lint PREFS           check a grammar project (diagnostics, exit 1 on errors)\n"
         "  check-file FILE.grm  check one grammar file on its own\n"
         "  stats PREFS          counts and phase timings for a project\n"
         "  build PREFS -o OUT   compile a project into a construction table (.ecgt)\n"
         "  dump TABLE           show what a table holds\n"
         "  checks               list the lint catalogue\n"
         "  lsp                  a language server for editors, over stdin and stdout\n\n"
         "`ecgc COMMAND --help` lists a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  std::string_view cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(std::cout);
    return 0;
  }
  ecgc::cli::Args args(argv + 2, static_cast<std::size_t>(argc - 2));
  if (cmd == "lint") return ecgc::cli::run_lint(args);
  if (cmd == "check-file") return ecgc::cli::run_check_file(args);
  if (cmd == "stats") return ecgc::cli::run_stats(args);
  if (cmd == "build") return ecgc::cli::run_build(args);
  if (cmd == "dump") return ecgc::cli::run_dump(args);
  if (cmd == "checks") return ecgc::cli::run_checks(args);
  if (cmd == "lsp") return ecgc::cli::run_lsp(args);
  std::cerr << "ecgc: unknown command '" << cmd << "'\n";
  usage(std::cerr);
  return 2;
}
