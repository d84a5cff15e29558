// One pipeline: `ecg ntuple`, `ecg run`, `ecg chat` and `ecg eval` turn a sentence into the
// same n-tuple, for a sentence that is understood and for one that is not (an unknown
// word). They all call dialog::understand (runtime/dialog/understand.hpp).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Ran {
  int status = -1;
  std::string out;
};

fs::path temp(const std::string& what) {
  return fs::temp_directory_path() / ("ecg_pipeline_test_" + std::to_string(getpid()) + "_" + what);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `ecg ARGS` with `input` on its standard input.
Ran ecg(const std::string& args, const std::string& input = "") {
  const fs::path exe = fs::path(CONSTRUE_BINARY_DIR) / "bin" / "ecg";
  REQUIRE(fs::exists(exe));
  const fs::path in = temp("in"), out = temp("out");
  std::ofstream(in, std::ios::binary) << input;
  const std::string command =
      exe.string() + " " + args + " < " + in.string() + " > " + out.string() + " 2> /dev/null";
  const int raw = std::system(command.c_str());
  Ran r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out)};
  fs::remove(in);
  fs::remove(out);
  return r;
}

json first_line(const std::string& text) {
  return json::parse(text.substr(0, text.find('\n')));
}

}  // namespace

TEST_CASE("ntuple, run, chat and eval give one n-tuple for a sentence", "[dialog][pipeline]") {
  const std::string understood = "Robot1, push the blue box East!";
  const std::string not_understood = "Robot1, fly to the blue box!";
  const fs::path dir = temp("corpus");
  fs::create_directories(dir);
  std::string corpus;
  int n = 0;
  for (const std::string& sentence : {understood, not_understood}) {
    INFO(sentence);
    const json ntuple = first_line(ecg("ntuple", sentence + "\n").out);
    CHECK(ntuple.at("predicate_type") == (sentence == understood ? "command" : "not_understood"));
    CHECK(first_line(ecg("run", sentence + "\n").out).at("ntuple") == ntuple);
    CHECK(first_line(ecg("chat --json", sentence + "\n").out).at("ntuple") == ntuple);
    const std::string file = "ntuple" + std::to_string(++n) + ".json";
    std::ofstream(dir / file) << ntuple.dump(2);
    corpus +=
        "=== item" + std::to_string(n) + "\n> " + sentence + "\nntuple-file: " + file + "\n\n";
  }
  // eval checks each item's n-tuple against the file ecg ntuple wrote: it passes only when
  // they are equal.
  std::ofstream(dir / "same.corpus") << corpus;
  const Ran eval = ecg("eval --db :memory: " + (dir / "same.corpus").string());
  INFO(eval.out);
  CHECK(eval.status == 0);
  fs::remove_all(dir);
}
