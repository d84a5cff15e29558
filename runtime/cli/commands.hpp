// The subcommands of the `ecg` tool. Each lives in its own cmd_*.cpp and receives the
// arguments after the subcommand name; it returns the process exit status
// (0 success, 1 the input was understood but something failed, 2 unusable arguments).
#pragma once

#include <span>
#include <string_view>

namespace construe::cli {

using Args = std::span<const char* const>;

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(Args args);
};

// Every subcommand, in the order `ecg --help` lists them.
std::span<const Command> commands();

}  // namespace construe::cli
