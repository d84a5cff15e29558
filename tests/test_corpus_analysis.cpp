// Every item of the project's corpora (corpora/en-robot, corpora/es-robot,
// corpora/en-solitaire, corpora/es-solitaire; the format is docs/corpus.md) through
// construe::Analyzer with the built tables (build/share/<name>.ecgt): the `analysis:`,
// `fact:`, `cxn:` and `unknown:` expectations of every turn. `:skip` items are not run;
// `:expected-failure` items must fail (one that passes is reported, so that the attribute
// gets removed). Every failure is reported as FILE:LINE with the item, the utterance and
// the failing expectation. The n-tuple, solver and world expectations belong to later
// stages and are not checked here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/table/table.hpp"

namespace fs = std::filesystem;
using construe::AnalysisResult;
using construe::Analyzer;
using construe::Table;
namespace corpus = construe::corpus;

namespace {

std::string table_path(const std::string& name) {
  return std::string(CONSTRUE_BINARY_DIR) + "/share/" + name + ".ecgt";
}

std::string corpus_path(const std::string& name) {
  return std::string(CONSTRUE_SOURCE_DIR) + "/corpora/" + name;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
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

std::string analysis_kind(const AnalysisResult& r) {
  if (r.ok && !r.analyses.empty()) return "complete";
  if (r.partial && !r.analyses.empty()) return "partial";
  return "none";
}

// Why one expectation fails for a result, or "" when it holds.
std::string check(const Table& table, const AnalysisResult& r, const corpus::Expectation& e) {
  using Kind = corpus::Expectation::Kind;
  switch (e.kind) {
    case Kind::Analysis: {
      std::string got = analysis_kind(r);
      if (got == trim(e.text)) return "";
      return "analysis is " + got + (r.error.empty() ? "" : " (" + r.error + ")");
    }
    case Kind::Fact: {
      if (r.analyses.empty()) return "no analysis to check the fact against";
      auto why = corpus::check_fact(r.analyses.front().semspec, e.text);
      return why ? *why : "";
    }
    case Kind::Construction: {
      if (r.analyses.empty()) return "no analysis";
      std::vector<std::string> w = words(e.text);
      if (w.empty()) return "cxn: needs a construction name";
      if (w.size() != 1 && w.size() != 3) return "cxn: NAME or NAME FROM TO";
      for (const construe::ConstructNode& n : r.analyses.front().tree) {
        if (table.construction_name(n.construction) != w[0]) continue;
        if (w.size() == 1) return "";
        if (std::to_string(n.begin) == w[1] && std::to_string(n.end) == w[2]) return "";
      }
      return "the best analysis does not use " + e.text;
    }
    case Kind::Unknown: {
      std::vector<std::string> want = words(e.text), got;
      for (std::uint32_t p : r.unknown_words)
        got.push_back(r.tokens[p].text);
      if (want == got) return "";
      std::string g;
      for (const std::string& s : got)
        g += (g.empty() ? "" : " ") + s;
      return "unknown words are [" + g + "]";
    }
    default:
      return "";  // n-tuple, solver and world expectations: later stages
  }
}

struct Outcome {
  std::size_t items = 0, utterances = 0, skipped = 0, expected_failures = 0;
  double microseconds = 0;
  std::vector<std::string> failures;
};

Outcome run_corpus(const std::string& name) {
  Outcome out;
  auto opened = Table::open(table_path(name));
  if (!opened) {
    out.failures.push_back("cannot open " + table_path(name) + ": " + opened.error().message);
    return out;
  }
  const Table& table = opened.value();
  auto read = corpus::read_corpus(corpus_path(name));
  if (!read) {
    out.failures.push_back(read.error().message);
    return out;
  }
  Analyzer analyzer(table);
  for (const corpus::Item& item : read.value().items) {
    ++out.items;
    if (item.skip) {
      ++out.skipped;
      continue;
    }
    std::vector<std::string> item_failures;
    for (const corpus::Turn& turn : item.turns) {
      // The analysis time of an utterance: the best of three runs (the machine may be busy).
      AnalysisResult r;
      double best = 0;
      for (int run = 0; run < 3; ++run) {
        auto t0 = std::chrono::steady_clock::now();
        r = analyzer.analyze(turn.utterance);
        double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                        .count();
        best = run == 0 ? us : std::min(best, us);
      }
      out.microseconds += best;
      ++out.utterances;
      for (const corpus::Expectation& e : turn.expect) {
        std::string why = check(table, r, e);
        if (why.empty()) continue;
        item_failures.push_back(item.file + ":" + std::to_string(e.line) + ": " + item.name +
                                ": '" + turn.utterance + "': " + e.text + ": " + why);
      }
    }
    if (item.expected_failure) {
      ++out.expected_failures;
      if (item_failures.empty()) {
        out.failures.push_back(item.file + ":" + std::to_string(item.line) + ": " + item.name +
                               ": passes although marked :expected-failure (" +
                               *item.expected_failure + ")");
      }
      continue;
    }
    for (std::string& f : item_failures)
      out.failures.push_back(std::move(f));
  }
  return out;
}

void report(const std::string& name, const Outcome& o) {
  std::ostringstream s;
  const double mean = o.utterances ? o.microseconds / static_cast<double>(o.utterances) : 0.0;
  s << name << ": " << o.items << " items, " << o.utterances << " utterances, " << o.skipped
    << " skipped, " << o.expected_failures << " expected failures, " << o.failures.size()
    << " failures; " << mean << " us per utterance";
  for (const std::string& f : o.failures)
    s << "\n  " << f;
  INFO(s.str());
  CHECK(o.items > 0);
  CHECK(o.failures.empty());
  WARN(s.str().substr(0, s.str().find('\n')));
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  // The speed goal of the robot grammars (optimised builds only): well under 100 us.
  CHECK(mean < 100.0);
#endif
}

}  // namespace

TEST_CASE("the English robot corpus analyses as expected", "[grammars][corpus]") {
  report("en-robot", run_corpus("en-robot"));
}

TEST_CASE("the Spanish robot corpus analyses as expected", "[grammars][corpus]") {
  report("es-robot", run_corpus("es-robot"));
}

TEST_CASE("the English solitaire corpus analyses as expected", "[grammars][corpus]") {
  report("en-solitaire", run_corpus("en-solitaire"));
}

TEST_CASE("the Spanish solitaire corpus analyses as expected", "[grammars][corpus]") {
  report("es-solitaire", run_corpus("es-solitaire"));
}

TEST_CASE("the corpora are big enough and hold the seed, negative and dialog items",
          "[grammars][corpus]") {
  struct Want {
    std::string name;
    std::size_t items, seed, negative, dialog;
  };
  for (const Want& w : {Want{"en-robot", 200, 10, 10, 15}, Want{"es-robot", 150, 9, 10, 15},
                        Want{"en-solitaire", 150, 12, 8, 6}, Want{"es-solitaire", 150, 12, 8, 3}}) {
    auto read = corpus::read_corpus(corpus_path(w.name));
    REQUIRE(read);
    std::size_t seed = 0, negative = 0, dialog = 0;
    for (const corpus::Item& item : read.value().items) {
      seed += item.has_tag("seed");
      negative += item.has_tag("negative");
      dialog += item.has_tag("dialog");
    }
    INFO(w.name << ": " << read.value().items.size() << " items, " << seed << " seed, " << negative
                << " negative, " << dialog << " dialog");
    CHECK(read.value().items.size() >= w.items);
    CHECK(seed >= w.seed);
    CHECK(negative >= w.negative);
    CHECK(dialog >= w.dialog);
  }
}
