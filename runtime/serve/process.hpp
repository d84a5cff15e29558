// Running another program of the tool chain (ecgc) as a process: an argument vector, no
// shell, standard output and standard error captured, a time limit.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "construe/result.hpp"

namespace construe::serve {

struct ProcessResult {
  int status = -1;  // the exit status; -1 when the process was killed or died of a signal
  bool timed_out = false;
  std::string out, err;
};

// Runs `argv[0]` (a path, not looked up on PATH) with `argv`; an error only when the
// process could not be started at all.
Result<ProcessResult, Error> run_process(const std::vector<std::string>& argv,
                                         std::chrono::milliseconds limit);

}  // namespace construe::serve
