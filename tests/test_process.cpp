// The process stage (runtime/process): programs run from argument vectors, so that paths
// and user text never meet a shell; input, output, status, time-outs.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

#include "construe/process/process.hpp"

namespace process = construe::process;

TEST_CASE("arguments reach the program as they are, never through a shell", "[process]") {
  const std::string hostile = "'$(touch /tmp/construe-process-test)' `id` ; rm -rf x | y";
  auto r = process::run({"/bin/echo", hostile, "two words"});
  REQUIRE(r.has_value());
  CHECK(r.value().ok());
  CHECK(r.value().out == hostile + " two words\n");
  CHECK_FALSE(std::filesystem::exists("/tmp/construe-process-test"));
}

TEST_CASE("standard input is given and both outputs are captured", "[process]") {
  process::Options o;
  o.input = std::string(200000, 'x') + "\nend\n";  // more than a pipe holds at once
  auto r = process::run({"cat"}, o);
  REQUIRE(r.has_value());
  CHECK(r.value().out == o.input);
  auto err = process::run({"sh", "-c", "echo out; echo err >&2; exit 3"});
  REQUIRE(err.has_value());
  CHECK(err.value().exit_code == 3);
  CHECK_FALSE(err.value().ok());
  CHECK(err.value().out == "out\n");
  CHECK(err.value().err == "err\n");
}

TEST_CASE("a program that runs too long is killed and says so", "[process]") {
  process::Options o;
  o.timeout = std::chrono::milliseconds(200);
  const auto start = std::chrono::steady_clock::now();
  auto r = process::run({"sleep", "30"}, o);
  REQUIRE(r.has_value());
  CHECK(r.value().timed_out);
  CHECK(r.value().signal != 0);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
}

TEST_CASE("a program that cannot be found is an error, not a status", "[process]") {
  auto r = process::run({"construe-no-such-program"});
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().message.find("construe-no-such-program") != std::string::npos);
  CHECK_FALSE(process::run({}).has_value());
  CHECK(process::find_program("sh").has_value());
  CHECK_FALSE(process::find_program("construe-no-such-program").has_value());
}

TEST_CASE("the working folder and extra environment are the child's", "[process]") {
  process::Options o;
  o.working_dir = "/";
  o.environment = {{"CONSTRUE_PROCESS_TEST", "a b"}};
  auto r = process::run({"sh", "-c", "pwd; printf '%s' \"$CONSTRUE_PROCESS_TEST\""}, o);
  REQUIRE(r.has_value());
  CHECK(r.value().out == "/\na b");
}
