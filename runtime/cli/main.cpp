// `ecg`: the run-time tool (analyze, ntuple, run, chat, eval, compare, coverage).
#include <cstring>
#include <iostream>

#include "commands.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "usage: ecg COMMAND [OPTIONS] [ARGS]\n\ncommands:\n";
  for (const auto& c : construe::cli::commands()) {
    out << "  " << c.name;
    for (std::size_t i = c.name.size(); i < 10; ++i)
      out << ' ';
    out << c.summary << '\n';
  }
  out << "\n`ecg COMMAND --help` describes a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  std::string_view name = argv[1];
  for (const auto& c : construe::cli::commands()) {
    if (c.name == name) {
      return c.run(construe::cli::Args(argv + 2, static_cast<std::size_t>(argc - 2)));
    }
  }
  std::cerr << "ecg: unknown command '" << name << "'\n";
  print_usage(std::cerr);
  return 2;
}
