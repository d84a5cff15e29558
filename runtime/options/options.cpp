#include "construe/options/options.hpp"

#include <iostream>
#include <vector>

namespace construe::options {

namespace po = boost::program_options;

namespace {

void print_usage(std::ostream& out, const Command& command,
                 const po::options_description& options) {
  if (!command.usage.empty()) out << "usage: " << command.usage << '\n';
  out << options;
}

}  // namespace

std::optional<int> parse(const Command& command, std::span<const char* const> args,
                         const po::options_description& options, po::variables_map& vm) {
  po::options_description all;
  all.add(options);
  po::positional_options_description positional;
  if (command.positional != nullptr) {
    if (command.max_positional == 1) {
      all.add_options()(command.positional, po::value<std::string>());
    } else {
      all.add_options()(command.positional, po::value<std::vector<std::string>>());
    }
    positional.add(command.positional, command.max_positional);
  }
  try {
    const std::vector<std::string> words(args.begin(), args.end());
    po::store(po::command_line_parser(words).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << command.program << ": " << e.what() << '\n';
    print_usage(std::cerr, command, options);
    return 2;
  }
  if (vm.count("help") != 0) {
    print_usage(std::cout, command, options);
    return 0;
  }
  return std::nullopt;
}

}  // namespace construe::options
