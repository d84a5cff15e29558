// A libFuzzer target for the tokenizer and the analyzer: any bytes in, a sane answer out.
// Built only with -DCONSTRUE_FUZZ=ON and clang (tests/cmake/analyzer.cmake):
//
//   cmake -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCONSTRUE_FUZZ=ON \
//         -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined
//   cmake --build build-fuzz --target fuzz_analyzer analyzer_test_tables
//   build-fuzz/bin/fuzz_analyzer -max_len=400 -timeout=5 CORPUS_DIR
//
// The table is $CONSTRUE_FUZZ_TABLE, or the compRobots table the build compiles for the
// tests. A seeded run of the same idea is part of the ordinary tests
// (test_analyzer_limits.cpp, "seeded random mutations").
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "analyzer/analyzer.hpp"

namespace {

construe::Analyzer& analyzer() {
  static std::unique_ptr<construe::Table> table;
  static std::unique_ptr<construe::Analyzer> a;
  if (!a) {
    const char* env = std::getenv("CONSTRUE_FUZZ_TABLE");
    std::string path = env ? env : std::string(CONSTRUE_BINARY_DIR) + "/tests/compRobots.ecgt";
    auto opened = construe::Table::open(path);
    if (!opened) {
      std::fprintf(stderr, "fuzz_analyzer: %s: %s\n", path.c_str(), opened.error().message.c_str());
      std::abort();
    }
    table = std::make_unique<construe::Table>(std::move(opened).value());
    construe::AnalyzerOptions o;
    o.timeout_ms = 500;
    a = std::make_unique<construe::Analyzer>(*table, o);
  }
  return *a;
}

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_analyzer: insane result: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  construe::AnalysisResult r = analyzer().analyze(text);
  const auto n = static_cast<std::uint32_t>(r.tokens.size());
  require(!(r.ok && r.partial), "complete and partial");
  require(!(r.ok || r.partial) || !r.analyses.empty(), "complete or partial without analysis");
  for (std::uint32_t p : r.unknown_words)
    require(p < n, "unknown word beyond the input");
  for (const construe::Analysis& a : r.analyses) {
    require(a.cost <= 0, "a cost above 0");
    for (const construe::ConstructNode& x : a.tree)
      require(x.begin < x.end && x.end <= n, "a node outside the input");
  }
  (void)construe::unknown_word_messages(r);
  return 0;
}
