// Hostile sentences and options through `ecg analyze`, `ecg ntuple` and `ecg run`: bytes that
// are not UTF-8 get a record with the error (they aborted all three with a JSON exception);
// --max-words and --timeout out of range are refused by name; n-tuples nested without end
// are refused at the depth bound.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "test_hostile_support.hpp"

using nlohmann::json;

namespace {

hostile::Ran ecg(std::vector<std::string> args, const std::string& input = "") {
  args.insert(args.begin(), hostile::binary("ecg").string());
  return hostile::run(args, input);
}

const std::string kLatin1 = "move \xff to the box";

}  // namespace

TEST_CASE("a sentence that is not UTF-8 gets a record with the error", "[analyzer][hostile]") {
  for (const char* command : {"analyze", "ntuple", "run"}) {
    INFO(command);
    // From standard input and as an argument.
    for (const bool from_stdin : {true, false}) {
      const hostile::Ran r = from_stdin ? ecg({command}, kLatin1 + "\n") : ecg({command, kLatin1});
      INFO(r.err);
      CHECK(r.status != -1);  // SIGABRT before
      CHECK(r.status == 1);
      const json record = json::parse(r.out);  // valid JSON, the bad byte as U+FFFD
      CHECK(record.dump().find("\xef\xbf\xbd") != std::string::npos);
      CHECK(r.out.find("the input is not valid UTF-8 (at byte 5)") != std::string::npos);
    }
  }
}

TEST_CASE("ecg analyze refuses --max-words and --timeout out of range", "[analyzer][hostile]") {
  struct Case {
    std::vector<std::string> args;
    std::string err;
  };
  const std::vector<Case> cases = {
      {{"--max-words", "-1"}, "ecg analyze: --max-words must be between 1 and 1000, got -1\n"},
      {{"--max-words", "60000"},
       "ecg analyze: --max-words must be between 1 and 1000, got 60000\n"},
      {{"--timeout", "-5"}, "ecg analyze: --timeout must be between 0 and 600000, got -5\n"},
      {{"--n", "-3"}, "ecg analyze: --n must be between 0 and 1000, got -3\n"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"analyze"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.push_back("Robot1, move north!");
    const hostile::Ran r = ecg(args);
    CHECK(r.status == 2);
    CHECK(r.err == c.err);
    CHECK(r.out.empty());
  }
}

TEST_CASE("ecg analyze marks a search its timeout cut short", "[analyzer][hostile]") {
  const hostile::Ran r = ecg({"analyze", "--timeout", "0", "Robot1, push the blue box East!"});
  CHECK(r.status == 1);
  const json record = json::parse(r.out);
  CHECK(record.at("stopped_by") == "timeout");
  CHECK_FALSE(record.at("error").get<std::string>().empty());
}

TEST_CASE("ecg run --ntuple refuses n-tuples nested past the bound at once",
          "[analyzer][hostile]") {
  const hostile::fs::path dir = hostile::scratch("nested_ntuple");
  const hostile::fs::path file = dir / "nested.json";
  std::ofstream(file) << std::string(100000, '[') << std::string(100000, ']') << '\n';
  const hostile::Ran r = ecg({"run", "--ntuple", file.string()});
  CHECK(r.status == 2);
  CHECK(r.err == file.string() + ":1: error: not valid JSON: nested deeper than 64 levels\n");
  hostile::fs::remove_all(dir);
}
