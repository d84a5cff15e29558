#include "construe/process/process.hpp"

#include <sys/wait.h>

#include <csignal>

#include <boost/asio/io_context.hpp>
#include <boost/process.hpp>
#include <future>

namespace construe::process {

namespace bp = boost::process;

namespace {

bp::environment child_environment(const Options& options) {
  bp::environment env = boost::this_process::environment();
  // set(), not operator[]: Boost 1.74's environment lookup compares the name with every
  // entry over the name's length and so reads past the end of shorter entries.
  for (const auto& [name, value] : options.environment)
    env.set(name, value);
  return env;
}

boost::filesystem::path resolve_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return boost::filesystem::path(program);
  return bp::search_path(program);
}

}  // namespace

std::optional<std::filesystem::path> find_program(const std::string& name) {
  const boost::filesystem::path found = bp::search_path(name);
  if (found.empty()) return std::nullopt;
  return std::filesystem::path(found.string());
}

Result<Finished, Error> run(const std::vector<std::string>& argv, const Options& options) {
  if (argv.empty()) return Error{"no program to run"};
  const boost::filesystem::path exe = resolve_program(argv[0]);
  if (exe.empty()) return Error{"cannot find the program '" + argv[0] + "' in PATH"};
  const std::vector<std::string> args(argv.begin() + 1, argv.end());
  const boost::filesystem::path cwd = options.working_dir.empty()
                                          ? boost::filesystem::current_path()
                                          : boost::filesystem::path(options.working_dir.string());
  boost::asio::io_context io;
  std::future<std::string> out, err;
  std::error_code start_error;
  // clang-format would take Boost.Process's `<` and `>` redirections for template brackets.
  // clang-format off
  bp::child child(exe, bp::args(args), bp::std_in < boost::asio::buffer(options.input),
                  bp::std_out > out, bp::std_err > err, bp::start_dir(cwd),
                  child_environment(options), io, start_error);
  // clang-format on
  if (start_error) return Error{"cannot run " + argv[0] + ": " + start_error.message()};
  Finished f;
  if (options.timeout) {
    io.run_for(*options.timeout);
    if (!io.stopped()) {  // still running (or still writing) at the deadline
      f.timed_out = true;
      std::error_code ignored;
      child.terminate(ignored);
      io.run();
    }
  } else {
    io.run();
  }
  std::error_code wait_error;
  child.wait(wait_error);
  if (f.timed_out) {  // terminate() reaped the child: the status is the kill's
    f.signal = SIGKILL;
  } else {
    const int status = child.native_exit_code();
    if (WIFEXITED(status)) f.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) f.signal = WTERMSIG(status);
  }
  f.out = out.get();
  f.err = err.get();
  return f;
}

}  // namespace construe::process
