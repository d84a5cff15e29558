// One pipeline: `ecg ntuple`, `ecg run`, `ecg chat` and `ecg eval` turn a sentence into the
// same n-tuple, for a sentence that is understood and for one that is not (an unknown
// word). They all call dialog::understand (construe/dialog/understand.hpp).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json first_line(const std::string& text) {
  return json::parse(text.substr(0, text.find('\n')));
}

json first_record(const std::vector<std::string>& args, const std::string& input) {
  const test_support::Ran r = test_support::run(test_support::binary("ecg"), args, input);
  INFO(r.both());
  REQUIRE(!r.out.empty());
  return first_line(r.out);
}

}  // namespace

TEST_CASE("ntuple, run, chat and eval give one n-tuple for a sentence", "[dialog][pipeline]") {
  const std::string understood = "Robot1, push the blue box East!";
  const std::string not_understood = "Robot1, fly to the blue box!";
  const fs::path dir =
      fs::temp_directory_path() / ("ecg_pipeline_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string corpus;
  int n = 0;
  for (const std::string& sentence : {understood, not_understood}) {
    INFO(sentence);
    const json ntuple = first_record({"ntuple"}, sentence + "\n");
    CHECK(ntuple.at("predicate_type") == (sentence == understood ? "command" : "not_understood"));
    CHECK(first_record({"run"}, sentence + "\n").at("ntuple") == ntuple);
    CHECK(first_record({"chat", "--json"}, sentence + "\n").at("ntuple") == ntuple);
    const std::string file = "ntuple" + std::to_string(++n) + ".json";
    std::ofstream(dir / file) << ntuple.dump(2);
    corpus +=
        "=== item" + std::to_string(n) + "\n> " + sentence + "\nntuple-file: " + file + "\n\n";
  }
  // eval checks each item's n-tuple against the file ecg ntuple wrote: it passes only when
  // they are equal.
  std::ofstream(dir / "same.corpus") << corpus;
  const test_support::Ran eval = test_support::run(
      test_support::binary("ecg"), {"eval", "--db", ":memory:", (dir / "same.corpus").string()});
  INFO(eval.both());
  CHECK(eval.status == 0);
  fs::remove_all(dir);
}
