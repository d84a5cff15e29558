// Running another program: always from an argument vector (no shell ever sees a path or a
// user's text), with its standard input given and its output captured.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "construe/result.hpp"

namespace construe::process {

struct Options {
  std::string input;                                 // written to the child's standard input
  std::optional<std::chrono::milliseconds> timeout;  // the child is killed when it runs longer
  std::filesystem::path working_dir;                 // empty: the caller's
  std::vector<std::pair<std::string, std::string>> environment;  // set on top of the caller's
};

struct Finished {
  int exit_code = -1;  // the status it exited with; -1 when a signal ended it
  int signal = 0;      // the signal that ended it, 0 when it exited
  bool timed_out = false;
  std::string out, err;  // what it wrote to standard output and standard error
  bool ok() const { return exit_code == 0 && !timed_out; }
};

// Runs argv[0] (a path, or a name looked up in PATH) with argv[1..]. Fails only when the
// program cannot be started; a program that starts and fails is a Finished with its status.
Result<Finished, Error> run(const std::vector<std::string>& argv, const Options& options = {});

// The full path of `name` in PATH, if there is one.
std::optional<std::filesystem::path> find_program(const std::string& name);

}  // namespace construe::process
