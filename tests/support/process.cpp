#include "support/process.hpp"

#include <catch2/catch.hpp>

#include <boost/process.hpp>
#include <boost/program_options/parsers.hpp>

#include "construe/process/process.hpp"

namespace test_support {

std::filesystem::path binary(const std::string& name) {
  return std::filesystem::path(CONSTRUE_BINARY_DIR) / "bin" / name;
}

Ran run(const std::filesystem::path& program, const std::vector<std::string>& args,
        const std::string& input) {
  std::vector<std::string> argv{program.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  construe::process::Options options;
  options.input = input;
  auto finished = construe::process::run(argv, options);
  INFO(program.string());
  REQUIRE(finished.has_value());
  Ran r;
  r.status = finished.value().exit_code;
  r.out = std::move(finished.value().out);
  r.err = std::move(finished.value().err);
  return r;
}

Ran run_line(const std::filesystem::path& program, const std::string& args,
             const std::string& input) {
  return run(program, boost::program_options::split_unix(args), input);
}

struct Background::Child {
  boost::process::child process;
};

Background::Background(const std::filesystem::path& program, const std::vector<std::string>& args,
                       const std::filesystem::path& out_file)
    : child_(new Child{boost::process::child(
          program.string(), boost::process::args(args), boost::process::std_out > out_file.string(),
          boost::process::std_err.close(), boost::process::std_in.close())}) {}

// boost::process::child ends a program still running when it is destroyed.
Background::~Background() = default;

bool Background::running() {
  return child_->process.running();
}

int Background::pid() const {
  return child_->process.id();
}

int Background::wait() {
  child_->process.wait();
  return child_->process.native_exit_code();
}

}  // namespace test_support
