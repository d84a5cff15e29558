// Running the programs under test (build/bin/ecg, ecgc, Graphviz, ...) as processes: the
// one way every test does it. Arguments go to the program as a vector; no shell runs.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace test_support {

struct Ran {
  int status = -1;  // the exit status; -1 when a signal ended the program
  std::string out, err;
  std::string both() const { return "stdout:\n" + out + "\nstderr:\n" + err; }
  std::string merged() const { return out + err; }
};

// build/bin/NAME.
std::filesystem::path binary(const std::string& name);

// Runs `program` with `args`, `input` on its standard input; fails the test when the
// program cannot be started at all.
Ran run(const std::filesystem::path& program, const std::vector<std::string>& args,
        const std::string& input = "");

// The same with the arguments written as one command line ("--json 'move north'"): split
// into words the way a POSIX shell splits them (quotes, backslashes), but no shell runs.
Ran run_line(const std::filesystem::path& program, const std::string& args,
             const std::string& input = "");

// A program left running while the test watches it (and perhaps kills it): standard output
// to `out_file`, standard error discarded. Boost.Process stays out of this header: it would
// add seconds of compilation to every test that includes it.
class Background {
 public:
  Background(const std::filesystem::path& program, const std::vector<std::string>& args,
             const std::filesystem::path& out_file);
  ~Background();
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  bool running();
  int pid() const;
  // Waits for the program to end; its exit status.
  int wait();

 private:
  struct Child;
  std::unique_ptr<Child> child_;
};

}  // namespace test_support
