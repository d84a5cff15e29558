// Command-line parsing shared by `ecgc` and `ecg` subcommands (Boost.program_options): the
// options a subcommand declares plus its positional words, --help, and usage errors.
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace construe::options {

struct Command {
  std::string_view program;          // "ecg" or "ecgc": the prefix of error messages
  std::string_view usage;            // printed before the options; may be empty
  const char* positional = nullptr;  // the name positional words are stored under
  int max_positional = -1;           // how many positional words it takes; -1: any number
};

// Parses `args` into `vm` and runs the options' notifiers. Returns nothing to go on, or the
// exit status: 0 after --help (the options printed on stdout), 2 after a usage error (the
// reason and the options printed on stderr).
std::optional<int> parse(const Command& command, std::span<const char* const> args,
                         const boost::program_options::options_description& options,
                         boost::program_options::variables_map& vm);

}  // namespace construe::options
