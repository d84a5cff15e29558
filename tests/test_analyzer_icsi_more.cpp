// The other grammar of master that the ICSI analyzer loads, base_old.prefs: every example
// sentence it analyses (../shared/ecg-grammars/reference/icsi-more-verdicts.txt, section
// "=== base_old.prefs") gets a complete analysis from ours with exactly ICSI's constructions
// and token spans. The table is built by the build (tests/cmake/analyzer.cmake).
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "test_analyzer_support.hpp"

namespace {

struct IcsiAnalysis {
  std::string sentence;
  bool parsed = false;
  std::vector<std::string> constructions;  // "NAME FROM TO", sorted
};

// The analyses after the "=== base_old.prefs" verdict: blocks "=== SENTENCE", "parsed: yes",
// then "Constructions Used:" with lines "NAME[id] (from, to)".
std::vector<IcsiAnalysis> read_base_old_analyses() {
  std::ifstream in(std::string(CONSTRUE_SHARED_DIR) +
                   "/ecg-grammars/reference/icsi-more-verdicts.txt");
  std::vector<IcsiAnalysis> out;
  const std::regex cxn(R"(^\s+(\S+)\[\d+\] \((\d+), (\d+)\)$)");
  bool in_base_old = false, in_cxns = false;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line.rfind("=== ", 0) == 0) {
      std::string title = line.substr(4);
      if (title.ends_with(".prefs")) {
        in_base_old = title == "base_old.prefs";
        continue;
      }
      if (!in_base_old) continue;
      out.push_back({title, false, {}});
      in_cxns = false;
    } else if (!in_base_old || out.empty()) {
      continue;
    } else if (line.rfind("parsed: yes", 0) == 0) {
      out.back().parsed = true;
    } else if (line.find("Constructions Used:") != std::string::npos) {
      in_cxns = true;
    } else if (line.find("Schemas Used:") != std::string::npos) {
      in_cxns = false;
    } else if (in_cxns && std::regex_match(line, m, cxn)) {
      out.back().constructions.push_back(m[1].str() + " " + m[2].str() + " " + m[3].str());
    }
  }
  for (IcsiAnalysis& a : out)
    std::sort(a.constructions.begin(), a.constructions.end());
  return out;
}

}  // namespace

TEST_CASE("base_old: every sentence ICSI analyses gets ICSI's constructions and spans",
          "[analyzer][icsi]") {
  const construe::Table* t =
      analyzer_test::open_table(std::string(CONSTRUE_BINARY_DIR) + "/tests/base_old.ecgt");
  if (!t) {
    WARN("skipped: " CONSTRUE_SHARED_DIR "/ecg-grammars is absent (set CONSTRUE_SHARED_DIR)");
    return;
  }
  std::vector<IcsiAnalysis> icsi = read_base_old_analyses();
  REQUIRE(icsi.size() == 3);  // he / he moved / he moved the block
  for (const IcsiAnalysis& a : icsi) {
    INFO(a.sentence);
    REQUIRE(a.parsed);
    REQUIRE(!a.constructions.empty());
    construe::Analyzer analyzer(*t);
    construe::AnalysisResult r = analyzer.analyze(a.sentence);
    CHECK(r.ok);
    CHECK(analyzer_test::joined(analyzer_test::best_constructions(*t, r)) ==
          analyzer_test::joined(a.constructions));
  }
}
