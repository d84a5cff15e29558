// Differential tests: the fast analyzer (chart, beams, lazy k-best with restriction) against
// the exhaustive reference analyzer (reference.hpp) on every compRobots sentence of the ICSI
// reference file and every utterance of the project's corpora. Their best analyses must
// agree: the same cost (within 1e-9), the same construction tree with spans, the same
// SemSpec, the same costs for the next analyses; where the reference finds no complete
// analysis the fast one must not either, and both must score the best partial cover alike.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "construe/analyzer/reference.hpp"
#include "construe/corpus/corpus.hpp"
#include "test_analyzer_support.hpp"

using construe::AnalysisResult;
using construe::Analyzer;
using construe::ReferenceResult;
using construe::Table;

namespace {

// Why the two analyses of one utterance disagree, or "".
std::string compare(const Table& t, const AnalysisResult& fast, const ReferenceResult& ref) {
  std::ostringstream why;
  // A result without any analysis always says why in its error (no cover at all, not a
  // limit): that agrees with a reference that finds nothing either.
  const bool both_empty =
      fast.analyses.empty() && fast.stopped_by.empty() && ref.costs.empty() && ref.partial.empty();
  if (!fast.error.empty() && !both_empty) return "the fast analyzer failed: " + fast.error;
  if (ref.costs.empty()) {
    if (fast.ok) return "the fast analyzer finds a complete analysis the reference does not have";
    if (fast.partial != !ref.partial.empty()) return "only one of them finds a partial cover";
    if (fast.partial && std::abs(fast.analyses[0].cost - ref.partial[0].cost) > 1e-9) {
      why << "partial cover costs differ: fast " << fast.analyses[0].cost << ", reference "
          << ref.partial[0].cost;
    }
    return why.str();
  }
  if (!fast.ok) return "the fast analyzer finds no complete analysis";
  const std::size_t n =
      std::min(ref.costs.size(), static_cast<std::size_t>(t.parameters().num_analyses));
  if (fast.analyses.size() != n) {
    why << "the fast analyzer returns " << fast.analyses.size() << " analyses, the reference has "
        << n;
    return why.str();
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(fast.analyses[k].cost - ref.costs[k]) > 1e-9) {
      why.precision(17);
      why << "analysis " << k << " costs " << fast.analyses[k].cost << ", the reference's "
          << ref.costs[k];
      return why.str();
    }
  }
  const std::string mine = analyzer_test::tree_text(t, fast.analyses[0], fast.candidates);
  for (const construe::Analysis& b : ref.best) {
    if (analyzer_test::tree_text(t, b, ref.candidates) != mine) continue;
    if (b.semspec.to_json() != fast.analyses[0].semspec.to_json())
      return "same tree, different SemSpec";
    return "";
  }
  why << "the best tree is not among the reference's best:\n  fast " << mine;
  for (const construe::Analysis& b : ref.best) {
    why << "\n  ref  " << analyzer_test::tree_text(t, b, ref.candidates);
  }
  return why.str();
}

struct Tally {
  std::size_t sentences = 0, complete = 0, partial = 0;
  double reference_ms = 0;
  std::vector<std::string> failures;
};

void run(const Table& t, const std::vector<std::string>& sentences, Tally& tally) {
  Analyzer fast(t);
  for (const std::string& s : sentences) {
    ++tally.sentences;
    AnalysisResult f = fast.analyze(s);
    auto t0 = std::chrono::steady_clock::now();
    ReferenceResult r = construe::reference_analyze(t, s);
    tally.reference_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!r.error.empty()) {
      tally.failures.push_back("'" + s + "': the reference refuses it: " + r.error);
      continue;
    }
    tally.complete += !r.costs.empty();
    tally.partial += !r.partial.empty();
    std::string why = compare(t, f, r);
    if (!why.empty()) tally.failures.push_back("'" + s + "': " + why);
  }
}

void report(const std::string& name, const Tally& tally) {
  std::ostringstream s;
  s << name << ": " << tally.sentences << " sentences, " << tally.complete << " complete, "
    << tally.partial << " partial; reference " << tally.reference_ms << " ms";
  WARN(s.str());
  for (const std::string& f : tally.failures)
    s << "\n  " << f;
  INFO(s.str());
  CHECK(tally.sentences > 0);
  CHECK(tally.failures.empty());
}

std::vector<std::string> corpus_utterances(const std::string& name) {
  std::vector<std::string> out;
  auto read = construe::corpus::read_corpus(std::string(CONSTRUE_SOURCE_DIR) + "/corpora/" + name);
  if (!read) return out;
  for (const auto& item : read.value().items) {
    for (const auto& turn : item.turns)
      out.push_back(turn.utterance);
  }
  return out;
}

// Sentences near the grammar's: each a corpus sentence with one or two words replaced,
// deleted or inserted (words from the same sentences), from a fixed seed. A mutation longer
// than the reference analyzer takes is left out: its refusal would say nothing about
// agreement.
std::vector<std::string> mutations(const std::vector<std::string>& sentences, std::size_t count,
                                   unsigned seed) {
  std::vector<std::vector<std::string>> split;
  std::vector<std::string> vocabulary;
  for (const std::string& s : sentences) {
    auto tokens = construe::tokenize(s);
    if (!tokens || tokens.value().empty()) continue;
    split.emplace_back();
    for (const construe::Token& tok : tokens.value()) {
      split.back().push_back(tok.text);
      vocabulary.push_back(tok.text);
    }
  }
  std::vector<std::string> out;
  std::mt19937 rng(seed);
  auto below = [&rng](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  for (std::size_t i = 0; i < count && !split.empty(); ++i) {
    std::vector<std::string> w = split[below(split.size())];
    for (std::size_t edits = 1 + below(2); edits > 0; --edits) {
      const std::size_t at = below(w.size() + 1);
      const std::size_t op = below(3);
      if (op == 0 && at < w.size()) {
        w[at] = vocabulary[below(vocabulary.size())];
      } else if (op == 1 && at < w.size() && w.size() > 1) {
        w.erase(w.begin() + static_cast<std::ptrdiff_t>(at));
      } else {
        w.insert(w.begin() + static_cast<std::ptrdiff_t>(at), vocabulary[below(vocabulary.size())]);
      }
    }
    if (w.size() > construe::ReferenceOptions{}.max_words) continue;
    std::string s;
    for (const std::string& x : w)
      s += (s.empty() ? "" : " ") + x;
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("the fast analyzer agrees with the reference on every compRobots sentence",
          "[analyzer][reference]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  std::vector<std::string> sentences = analyzer_test::icsi_sentences();
  REQUIRE(sentences.size() == 40);
  Tally tally;
  run(*analyzer_test::comp_robots(), sentences, tally);
  report("compRobots", tally);
  CHECK(tally.complete >= 21);
}

TEST_CASE("the fast analyzer agrees with the reference on the project's corpora",
          "[analyzer][reference]") {
  for (std::string name : {"en-robot", "es-robot"}) {
    const Table* t = analyzer_test::own_grammar(name);
    std::vector<std::string> utterances = corpus_utterances(name);
    if (!t || utterances.empty()) {
      WARN("skipped " << name << ": its table or corpus is not there yet");
      continue;
    }
    Tally tally;
    run(*t, utterances, tally);
    report(name, tally);
  }
}

TEST_CASE("the fast analyzer agrees with the reference on sentences near the corpora",
          "[analyzer][reference]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Tally icsi;
  run(*analyzer_test::comp_robots(), mutations(analyzer_test::icsi_sentences(), 300, 4), icsi);
  report("compRobots mutations", icsi);
  CHECK(icsi.complete > 10);
  for (std::string name : {"en-robot", "es-robot"}) {
    const Table* t = analyzer_test::own_grammar(name);
    std::vector<std::string> utterances = corpus_utterances(name);
    if (!t || utterances.empty()) continue;
    Tally tally;
    run(*t, mutations(utterances, 300, 5), tally);
    report(name + " mutations", tally);
  }
}

// The comparison must be able to fail: with a beam of one complete instance per span the
// fast analyzer loses analyses, and the differential test has to notice.
TEST_CASE("the differential comparison notices a crippled fast analyzer", "[analyzer][reference]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  construe::AnalyzerOptions narrow;
  narrow.max_cell_passives = 1;
  Analyzer fast(t, narrow);
  std::size_t disagreements = 0;
  for (const std::string& s : analyzer_test::icsi_sentences()) {
    disagreements += !compare(t, fast.analyze(s), construe::reference_analyze(t, s)).empty();
  }
  CHECK(disagreements > 0);
}

TEST_CASE("the reference analyzer refuses long input and reports its budget",
          "[analyzer][reference]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  std::string long_input;
  for (int i = 0; i < 30; ++i)
    long_input += "box ";
  ReferenceResult r = construe::reference_analyze(t, long_input);
  CHECK(r.error.find("at most 20 tokens") != std::string::npos);
  CHECK(r.costs.empty());
  construe::ReferenceOptions tiny;
  tiny.max_instances = 50;
  r = construe::reference_analyze(t, "robot1, move to the blue box!", tiny);
  CHECK(r.error.find("stopped at 50 instances") != std::string::npos);
  CHECK(construe::reference_analyze(t, "").error == "the input has no words");
}
