// bench_analyzer TABLE SENTENCES [--reps N] [--warmup N] [--semspecs N] [--each] [--figure NAME]:
// how fast the analyzer is.
// SENTENCES is a corpus (a .corpus file or a folder of them, docs/corpus.md: every
// utterance), a .prefs file (its EXAMPLE_SENTENCES), or a text file with one sentence per
// line. After `warmup` passes over the sentences it times `reps` passes, every analysis
// on its own, and prints the median and 95th percentile time per sentence, sentences per
// second, and the process's peak resident memory (getrusage). --each adds the median of
// every sentence. --semspecs N builds the SemSpec of the best N analyses only, as `ecg
// analyze` and a dialog turn do (N = 1); by default every returned analysis gets one.
// --figure NAME adds a `figure` line (median, 10th and 90th percentile) for tools/bench.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/bench/stats.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/table/table.hpp"
#include "construe/text/strings.hpp"

namespace {

using construe::Result;

// The EXAMPLE_SENTENCES ::== ... ; block of a prefs file.
std::vector<std::string> prefs_examples(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    std::string t(construe::text::trim(line));
    if (!inside) {
      inside = t.rfind("EXAMPLE_SENTENCES", 0) == 0;
    } else if (t == ";") {
      break;
    } else if (!t.empty() && t.rfind("//", 0) != 0) {
      out.push_back(t);
    }
  }
  return out;
}

Result<std::vector<std::string>, construe::Error> read_sentences(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path) || path.ends_with(".corpus")) {
    auto corpus = construe::corpus::read_corpus(path);
    if (!corpus) return construe::failure(corpus.error());
    std::vector<std::string> out;
    for (const auto& item : corpus.value().items) {
      for (const auto& turn : item.turns)
        out.push_back(turn.utterance);
    }
    return out;
  }
  if (!fs::exists(path)) return construe::failure(construe::Error{path + ": no such file"});
  if (path.ends_with(".prefs")) return prefs_examples(path);
  std::vector<std::string> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!construe::text::trim(line).empty()) out.emplace_back(construe::text::trim(line));
  }
  return out;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_analyzer TABLE SENTENCES [--reps N] [--warmup N] [--semspecs N] "
               "[--each] [--figure NAME]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  int reps = 200, warmup = 20;
  bool each = false;
  construe::AnalyzerOptions options;
  std::string figure;
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc) {
      reps = std::atoi(argv[++i]);
    } else if (a == "--warmup" && i + 1 < argc) {
      warmup = std::atoi(argv[++i]);
    } else if (a == "--semspecs" && i + 1 < argc) {
      options.semspecs = std::atoi(argv[++i]);
    } else if (a == "--figure" && i + 1 < argc) {
      figure = argv[++i];
    } else if (a == "--each") {
      each = true;
    } else {
      return usage();
    }
  }
  auto table = construe::Table::open(argv[1]);
  if (!table) {
    std::fprintf(stderr, "bench_analyzer: %s\n", table.error().message.c_str());
    return 2;
  }
  auto sentences = read_sentences(argv[2]);
  if (!sentences || sentences.value().empty()) {
    std::fprintf(stderr, "bench_analyzer: %s\n",
                 sentences ? "no sentences" : sentences.error().message.c_str());
    return 2;
  }
  const std::vector<std::string>& s = sentences.value();
  construe::Analyzer analyzer(table.value(), options);
  std::size_t complete = 0, partial = 0, failed = 0;
  for (const std::string& x : s) {
    construe::AnalysisResult r = analyzer.analyze(x);
    complete += r.ok;
    partial += r.partial;
    failed += !r.ok && !r.partial;
  }
  for (int w = 0; w < warmup; ++w) {
    for (const std::string& x : s)
      analyzer.analyze(x);
  }
  std::vector<std::vector<double>> per(s.size());
  std::vector<double> all;
  all.reserve(s.size() * static_cast<std::size_t>(reps));
  double total_us = 0;
  for (int rep = 0; rep < reps; ++rep) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      auto t0 = std::chrono::steady_clock::now();
      construe::AnalysisResult r = analyzer.analyze(s[i]);
      double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      per[i].push_back(us);
      all.push_back(us);
      total_us += us;
    }
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("table      %s\nsentences  %zu from %s (%zu complete, %zu partial, %zu none)\n",
              argv[1], s.size(), argv[2], complete, partial, failed);
  std::printf("runs       %d warm-up + %d timed passes, %zu analyses\n", warmup, reps, all.size());
  std::printf("median     %.1f us per sentence\np95        %.1f us\np99        %.1f us\n",
              construe::bench::quantile(all, 0.5), construe::bench::quantile(all, 0.95),
              construe::bench::quantile(all, 0.99));
  std::printf("max        %.1f us\nmean       %.1f us\n", construe::bench::quantile(all, 1.0),
              total_us / static_cast<double>(all.size()));
  std::printf("throughput %.0f sentences per second\npeak RSS   %.1f MB\n",
              1e6 * static_cast<double>(all.size()) / total_us,
              static_cast<double>(ru.ru_maxrss) / 1024.0);
  if (!figure.empty()) {
    std::printf("figure\t%s\t%.4g\t%.4g\t%.4g\tus\tlower\n", figure.c_str(),
                construe::bench::quantile(all, 0.5), construe::bench::quantile(all, 0.1),
                construe::bench::quantile(all, 0.9));
  }
  if (each) {
    for (std::size_t i = 0; i < s.size(); ++i)
      std::printf("%10.1f us  %s\n", construe::bench::quantile(per[i], 0.5), s[i].c_str());
  }
  return 0;
}
