// The world library (libconstrue_world_simbody.so) is loaded only by commands that simulate:
// the dynamic loader's own log (LD_DEBUG=libs) of `ecg analyze`, `ecg ntuple` and `ecg
// version` names no Simbody library, while that of `ecg run` does (so the check can see one).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "construe/process/process.hpp"
#include "support/process.hpp"

namespace {

// What the loader said while `ecg ARGS` ran.
std::string loader_log(const std::vector<std::string>& args) {
  std::vector<std::string> argv{test_support::binary("ecg").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  construe::process::Options options;
  options.environment = {{"LD_DEBUG", "libs"}};
  auto finished = construe::process::run(argv, options);
  REQUIRE(finished.has_value());
  INFO(finished.value().err);
  CHECK(finished.value().exit_code != -1);
  return finished.value().err;
}

bool loads_simbody(const std::string& log) {
  return log.find("libSimTK") != std::string::npos ||
         log.find("libconstrue_world_simbody") != std::string::npos;
}

}  // namespace

TEST_CASE("commands that do not simulate do not load Simbody", "[world][library]") {
  const std::vector<std::vector<std::string>> commands = {
      {"version"},
      {"analyze", "Robot1, push the blue box East!"},
      {"analyze", ""},
      {"ntuple", "Robot1, push the blue box East!"},
      {"ntuple", "--lang", "es", "Robot1, empuje la caja azul al este!"}};
  for (const auto& args : commands) {
    INFO(args.front());
    const std::string log = loader_log(args);
    CHECK(log.find("calling init") != std::string::npos);  // the loader did report
    CHECK_FALSE(loads_simbody(log));
  }
}

TEST_CASE("a command that simulates loads the world library", "[world][library]") {
  const std::string log = loader_log({"run", "Robot1, push the blue box East!"});
  CHECK(log.find("libconstrue_world_simbody") != std::string::npos);
  CHECK(log.find("libSimTKsimbody") != std::string::npos);
}
