// The ecgc subcommands; each takes the arguments after its name and returns the exit status.
#pragma once

#include <span>

namespace ecgc::cli {

using Args = std::span<const char* const>;

int run_lint(Args args);
int run_check_file(Args args);
int run_stats(Args args);
int run_build(Args args);
int run_dump(Args args);
int run_checks(Args args);
int run_lsp(Args args);

}  // namespace ecgc::cli
