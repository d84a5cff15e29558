// `ecg analyze` as a process (build/bin/ecg): one JSON record per sentence, from the
// command line or from stdin; unknown words reported by name and position; --dot output
// that Graphviz renders (when `dot` is installed); clear failures for a bad table.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <boost/program_options/parsers.hpp>

#include "construe/process/process.hpp"
#include "support/process.hpp"
#include "test_analyzer_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using test_support::Ran;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `ecg analyze ARGS`, with `input` on stdin; `pipe_to` (a command line) takes stdout
// when not empty.
Ran analyze(const std::string& args, const std::string& input = "",
            const std::string& pipe_to = "") {
  const fs::path exe = test_support::binary("ecg");
  REQUIRE(fs::exists(exe));
  Ran r = test_support::run_line(exe, "analyze " + args, input);
  if (pipe_to.empty()) return r;
  const auto words = boost::program_options::split_unix(pipe_to);
  Ran piped = test_support::run(words.front(), {words.begin() + 1, words.end()}, r.out);
  piped.err = r.err + piped.err;
  return piped;
}

std::vector<json> records(const std::string& out) {
  std::vector<json> r;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    r.push_back(json::parse(line));
  return r;
}

std::string table_arg() {
  return "-t " + std::string(CONSTRUE_BINARY_DIR) + "/tests/compRobots.ecgt";
}

}  // namespace

TEST_CASE("ecg analyze prints one JSON record per sentence", "[analyzer][cli]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Ran r = analyze(table_arg() + " " + quoted("robot1, move to the blue box!") + " " +
                  quoted("where is box1?"));
  INFO(r.err);
  CHECK(r.status == 0);
  std::vector<json> got = records(r.out);
  REQUIRE(got.size() == 2);
  for (const json& j : got) {
    for (const char* key :
         {"input", "tokens", "ok", "partial", "cost", "costs", "tree", "semspec", "analyses"}) {
      INFO(key);
      CHECK(j.contains(key));
    }
    CHECK(j["ok"] == true);
    CHECK(j["semspec"]["nodes"].is_array());
  }
  CHECK(got[0]["tokens"] == json::array({"robot1", ",", "move", "to", "the", "blue", "box", "!"}));
  CHECK(got[0]["tree"]["cxn"] == "ROOT");
  CHECK(got[0]["tree"]["span"] == json::array({0, 8}));
  CHECK(got[1]["costs"].size() == got[1]["analyses"].get<std::size_t>());
}

TEST_CASE("ecg analyze reads one sentence per line from stdin", "[analyzer][cli]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Ran r = analyze(table_arg() + " --n 2",
                  "robot1, push the blue box north!\r\n\nblorp\nwhich boxes are red?\n");
  std::vector<json> got = records(r.out);
  REQUIRE(got.size() == 4);
  CHECK(got[0]["input"] == "robot1, push the blue box north!");  // the \r is dropped
  CHECK(got[0]["ok"] == true);
  CHECK(got[0]["costs"].size() == 2);
  CHECK(got[1]["error"] == "the input has no words");
  CHECK(got[3]["ok"] == true);
  CHECK(r.status == 1);  // not every sentence has a complete analysis
}

TEST_CASE("ecg analyze reports unknown words by name and position", "[analyzer][cli]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Ran r = analyze(table_arg() + " " + quoted("move the blorp"));
  std::vector<json> got = records(r.out);
  REQUIRE(got.size() == 1);
  CHECK(got[0]["messages"] == json::array({"unknown word 'blorp' at position 3"}));
  CHECK(got[0]["unknown_words"] == json::parse(R"([{"position": 3, "word": "blorp"}])"));
  CHECK(got[0]["partial"] == true);  // the other words are still analysed
  CHECK(got[0].contains("roots"));
}

TEST_CASE("ecg analyze --dot prints DOT that Graphviz renders", "[analyzer][cli]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Ran r = analyze(table_arg() + " --dot " + quoted("robot1, move to the blue box!"));
  CHECK(r.status == 0);
  CHECK(r.out.rfind("digraph", 0) == 0);
  CHECK(r.out.find("MotionPath") != std::string::npos);
  if (!construe::process::find_program("dot")) {
    WARN("skipped rendering: Graphviz `dot` is not installed");
    return;
  }
  Ran svg =
      analyze(table_arg() + " --dot " + quoted("robot1, move to the blue box!"), "", "dot -Tsvg");
  INFO(svg.err);
  CHECK(svg.status == 0);
  CHECK(svg.out.find("<svg") != std::string::npos);
  CHECK(svg.out.find("MotionPath") != std::string::npos);
}

TEST_CASE("ecg analyze fails clearly without a usable table", "[analyzer][cli]") {
  Ran r = analyze("-t /nonexistent/table.ecgt x");
  CHECK(r.status == 2);
  CHECK(r.err.find("cannot open table /nonexistent/table.ecgt") != std::string::npos);
  CHECK(r.out.empty());
}

// Known bug, not the analyzer's: the JSON writer (runtime/cli/common.cpp) throws on the raw
// input when it is not UTF-8, and the process aborts. [!shouldfail] keeps the suite green and
// reports the test as passing-unexpectedly once the CLI is fixed, so the tag gets removed.
TEST_CASE("ecg analyze answers invalid UTF-8 with a JSON error record",
          "[analyzer][cli]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Ran r = analyze(table_arg(), "move \xff to\nwhere is box1?\n");
  INFO(r.err);
  CHECK(r.status == 1);
  std::vector<json> got;
  REQUIRE_NOTHROW(got = records(r.out));
  REQUIRE(got.size() == 2);
  CHECK(got[0]["error"].get<std::string>().find("not valid UTF-8") != std::string::npos);
  CHECK(got[1]["ok"] == true);
}
