// The golden ICSI comparison (tests/data/icsi): every sentence of the ICSI analyzer's
// results for compRobots (../shared/ecg-grammars/reference/compRobots-icsi-analyzer.txt)
// through our analyzer on the same grammar, checked against tests/data/icsi/
// compRobots.corpus: whether it analyses, its constructions and spans (the whole list, not
// a subset), the SemSpec facts, the unknown words. The corpus is itself checked against the
// ICSI file, so that it cannot drift from what ICSI did: where an item claims ICSI's
// construction list, the list must be ICSI's; where it differs, differences.md must say
// why; unknown words must be ICSI's; and for the sentences ICSI finds no parse for, the
// exhaustive reference analyzer must agree that the grammar has none.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "construe/analyzer/reference.hpp"
#include "construe/corpus/corpus.hpp"
#include "test_analyzer_support.hpp"

using analyzer_test::best_constructions;
using analyzer_test::joined;
using construe::AnalysisResult;
using construe::Table;
namespace corpus = construe::corpus;

namespace {

const std::string kData = std::string(CONSTRUE_SOURCE_DIR) + "/tests/data/icsi/";

// One block of the ICSI results file.
struct IcsiRecord {
  std::string sentence;
  bool parsed = false;
  std::vector<std::string> constructions;  // "NAME FROM TO", sorted
  std::vector<std::string> unknown;
};

// Keyed like the corpus items: "example 3", "seeds-punct 1", "seeds-nopunct 7".
std::map<std::string, IcsiRecord> read_icsi() {
  std::map<std::string, IcsiRecord> out;
  std::map<std::string, int> counts;
  std::ifstream in(analyzer_test::icsi_reference_file());
  IcsiRecord* cur = nullptr;
  const std::regex cxn(R"(^  (\S+)\[\d+\] \((\d+), (\d+)\)$)");
  const std::regex unknown(R"(unknown words identified: \[(.*)\])");
  bool in_cxns = false;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line.rfind("=== ", 0) == 0) {
      cur = nullptr;
      IcsiRecord r;
      r.sentence = line.substr(4);
      std::getline(in, line);  // "set: NAME"
      std::string set = line.substr(5);
      if (set == "EXAMPLE_SENTENCES") set = "example";
      std::string key = set + " " + std::to_string(++counts[set]);
      cur = &(out[key] = std::move(r));
      in_cxns = false;
    } else if (!cur) {
      continue;
    } else if (line.rfind("parsed: yes", 0) == 0) {
      cur->parsed = true;
    } else if (line.rfind("constructions", 0) == 0) {
      in_cxns = true;
    } else if (in_cxns && std::regex_match(line, m, cxn)) {
      cur->constructions.push_back(m[1].str() + " " + m[2].str() + " " + m[3].str());
    } else if (std::regex_search(line, m, unknown)) {
      std::istringstream words(std::regex_replace(m[1].str(), std::regex(","), " "));
      for (std::string w; words >> w;)
        cur->unknown.push_back(w);
    } else {
      in_cxns = false;
    }
  }
  for (auto& [key, r] : out)
    std::sort(r.constructions.begin(), r.constructions.end());
  return out;
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.pop_back();
  std::size_t b = s.find_first_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

std::string kind_of(const AnalysisResult& r) {
  if (r.ok) return "complete";
  return r.partial ? "partial" : "none";
}

// Every way one corpus item fails, against our analysis and against the ICSI record.
void check_item(const Table& t, const corpus::Item& item, const IcsiRecord* icsi,
                const std::string& differences, std::vector<std::string>& failures) {
  auto fail = [&](int line, const std::string& why) {
    failures.push_back("compRobots.corpus:" + std::to_string(line) + ": " + item.name + ": " + why);
  };
  if (item.turns.size() != 1) return fail(item.line, "expected one utterance");
  const corpus::Turn& turn = item.turns.front();
  construe::Analyzer analyzer(t);
  AnalysisResult r = analyzer.analyze(turn.utterance);
  std::vector<std::string> want_cxns;
  std::vector<std::string> unknown;
  for (std::uint32_t p : r.unknown_words)
    unknown.push_back(r.tokens[p].text);
  for (const corpus::Expectation& e : turn.expect) {
    using Kind = corpus::Expectation::Kind;
    if (e.kind == Kind::Analysis && kind_of(r) != trim(e.text)) {
      fail(e.line, "analysis is " + kind_of(r) + (r.error.empty() ? "" : " (" + r.error + ")"));
    } else if (e.kind == Kind::Fact) {
      if (r.analyses.empty()) {
        fail(e.line, "no analysis for fact " + e.text);
      } else if (auto why = corpus::check_fact(r.analyses.front().semspec, e.text)) {
        fail(e.line, *why);
      }
    } else if (e.kind == Kind::Construction) {
      want_cxns.push_back(joined(words(e.text), " "));
    } else if (e.kind == Kind::Unknown && words(e.text) != unknown) {
      fail(e.line, "unknown words are [" + joined(unknown) + "]");
    }
  }
  std::sort(want_cxns.begin(), want_cxns.end());
  if (!want_cxns.empty() && want_cxns != best_constructions(t, r)) {
    fail(turn.line, "constructions are " + joined(best_constructions(t, r)));
  }
  if (!icsi) return fail(item.line, "no such sentence in the ICSI file");
  if (icsi->sentence != turn.utterance)
    return fail(turn.line, "ICSI's sentence is '" + icsi->sentence + "'");
  if (item.has_tag("icsi-complete") != icsi->parsed)
    fail(item.line, "the icsi-complete tag is wrong");
  if (item.has_tag("icsi-unknown") && icsi->unknown != unknown) {
    fail(item.line, "ICSI's unknown words are [" + joined(icsi->unknown) + "], ours [" +
                        joined(unknown) + "]");
  }
  const bool same = icsi->parsed && icsi->constructions == want_cxns;
  if (item.has_tag("icsi-differs")) {
    if (same) fail(item.line, "tagged icsi-differs but the constructions are ICSI's");
    if (differences.find(turn.utterance) == std::string::npos)
      fail(item.line, "differences.md does not discuss it");
  } else if (icsi->parsed && !same) {
    fail(item.line, "ICSI's constructions are " + joined(icsi->constructions));
  }
  if (item.has_tag("icsi-none")) {
    construe::ReferenceResult ref = construe::reference_analyze(t, turn.utterance);
    if (!ref.error.empty() || !ref.costs.empty()) {
      fail(item.line, "the reference analyzer finds " + std::to_string(ref.costs.size()) +
                          " analyses " + ref.error);
    }
    if (!r.partial) fail(item.line, "no best partial analysis");
  }
}

}  // namespace

TEST_CASE("the compRobots sentences analyse as the golden ICSI comparison says",
          "[analyzer][icsi]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  auto items = corpus::read_corpus_file(kData + "compRobots.corpus");
  REQUIRE(items);
  std::ifstream md(kData + "differences.md");
  std::stringstream differences;
  differences << md.rdbuf();
  const std::map<std::string, IcsiRecord> icsi = read_icsi();
  REQUIRE(icsi.size() == 40);
  std::vector<std::string> failures;
  std::map<std::string, int> tags;
  for (const corpus::Item& item : items.value()) {
    auto found = icsi.find(item.name);
    check_item(t, item, found == icsi.end() ? nullptr : &found->second, differences.str(),
               failures);
    for (const std::string& tag : item.tags)
      ++tags[tag];
  }
  INFO(joined(failures, "\n"));
  CHECK(failures.empty());
  CHECK(items.value().size() == icsi.size());
  CHECK(tags["icsi-complete"] == 21);
  CHECK(tags["icsi-unknown"] == 10);
  CHECK(tags["icsi-differs"] == 4);
}
