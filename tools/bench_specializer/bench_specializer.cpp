// Specializer timing: for every utterance of a corpus that analyses, the time to turn its
// SemSpec into an n-tuple (templates) and resolve it (discourse), medians over repeats.
// Not a test; prints figures.
//
//   bench_specializer [--lang en|es | -t TABLE] [--repeats N] CORPUS...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/bench/stats.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace {}  // namespace

int main(int argc, char** argv) {
  std::string table_path, lang = "en";
  int repeats = 200;
  std::vector<std::string> corpora;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if ((a == "-t" || a == "--table") && i + 1 < argc) {
      table_path = argv[++i];
    } else if (a == "--lang" && i + 1 < argc) {
      lang = argv[++i];
    } else if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else {
      corpora.push_back(a);
    }
  }
  if (table_path.empty())
    table_path = std::string(CONSTRUE_BINARY_DIR) + "/share/" + lang + "-robot.ecgt";
  if (corpora.empty())
    corpora.push_back(std::string(CONSTRUE_SOURCE_DIR) + "/corpora/" + lang + "-robot");
  auto table = construe::Table::open(table_path);
  if (!table) {
    std::cerr << table.error().message << '\n';
    return 2;
  }
  auto specializer = construe::Specializer::create(table.value());
  if (!specializer) {
    std::cerr << specializer.error().message << '\n';
    return 2;
  }
  construe::Analyzer analyzer(table.value());
  std::vector<construe::SemSpec> semspecs;
  std::vector<std::string> inputs;
  for (const std::string& c : corpora) {
    auto corpus = construe::corpus::read_corpus(c);
    if (!corpus) {
      std::cerr << corpus.error().message << '\n';
      return 2;
    }
    for (const auto& item : corpus.value().items) {
      for (const auto& turn : item.turns) {
        auto r = analyzer.analyze(turn.utterance);
        if (!r.ok) continue;
        semspecs.push_back(std::move(r.analyses.front().semspec));
        inputs.push_back(turn.utterance);
      }
    }
  }
  using Clock = std::chrono::steady_clock;
  std::vector<double> per_utterance;
  std::size_t checksum = 0;
  for (std::size_t i = 0; i < semspecs.size(); ++i) {
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
      construe::Discourse discourse(table.value(), specializer.value().task());
      auto t0 = Clock::now();
      nlohmann::json n = discourse.resolve(specializer.value().specialize(semspecs[i], inputs[i]));
      times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      checksum += n.size();
    }
    per_utterance.push_back(construe::bench::quantile(times, 0.5));
  }
  double total = 0;
  for (double t : per_utterance)
    total += t;
  std::printf(
      "%s: %zu utterances, specialization + discourse per utterance (median of %d repeats):\n",
      table_path.c_str(), per_utterance.size(), repeats);
  std::printf(
      "  median %.2f us, p95 %.2f us, max %.2f us, mean %.2f us, %.0f utterances/s (check %zu)\n",
      construe::bench::quantile(per_utterance, 0.5), construe::bench::quantile(per_utterance, 0.95),
      construe::bench::quantile(per_utterance, 1.0),
      per_utterance.empty() ? 0.0 : total / static_cast<double>(per_utterance.size()),
      per_utterance.empty() ? 0.0 : 1e6 * static_cast<double>(per_utterance.size()) / total,
      checksum);
  return 0;
}
