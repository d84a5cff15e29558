// Options shared by the ecgc subcommands.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ecgc/diagnostic.hpp"

namespace ecgc::cli {

struct OutputOptions {
  bool json = false;
  bool summary = false;
  bool warnings_as_errors = false;
  bool no_warnings = false;
  bool strict = false;                // what the ICSI reader tolerates is an error
  std::vector<std::string> disabled;  // check ids not to report
};

void add_output_options(boost::program_options::options_description& opts, OutputOptions& out);

// Parses `args` with one required positional argument stored in `positional`. Returns -1 to
// go on, or the exit status (0 after --help, 2 after a usage error).
int parse_command(Args args, boost::program_options::options_description& opts,
                  const char* positional_name, std::string& positional);

// Drops disabled warnings and applies -Werror, --strict and -w (errors are never dropped).
void apply_severity_options(Diagnostics& diags, const OutputOptions& out);

}  // namespace ecgc::cli
