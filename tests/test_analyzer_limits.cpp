// Long and hostile input: the analyzer must answer every input with a clear result or a
// clear error, within its limits (AnalyzerOptions: max_words, timeout_ms, max_items,
// max_unifications), and never crash. Every result is also checked for sanity: trees
// inside the input, roots left to right, costs that are log-probabilities, unknown words
// that exist. A seeded random mutation run (what the libFuzzer target tools/fuzz/fuzz_analyzer
// does without coverage guidance, docs/fuzzing.md) closes the file.
#include <catch2/catch.hpp>

#include <chrono>
#include <random>

#include "construe/text/utf8.hpp"
#include "test_analyzer_support.hpp"

using construe::AnalysisResult;
using construe::Analyzer;
using construe::AnalyzerOptions;
using construe::Table;

namespace {

// Why a result is not sane, or "".
std::string insanity(const AnalysisResult& r) {
  const auto n = static_cast<std::uint32_t>(r.tokens.size());
  if (r.ok && r.partial) return "both complete and partial";
  if ((r.ok || r.partial) && r.analyses.empty()) return "complete or partial without an analysis";
  if (!r.error.empty() && r.ok) return "an error and a complete analysis";
  if (r.analyses.empty() && r.error.empty()) return "no analysis and no error";
  if (!r.error.empty() && r.error.find("limit") != std::string::npos && r.stopped_by.empty() &&
      r.error.find("--max-words") == std::string::npos) {
    return "stopped at a limit without saying which in stopped_by";
  }
  for (std::uint32_t p : r.unknown_words) {
    if (p >= n) return "an unknown word beyond the input";
  }
  for (std::uint32_t p : r.left_out) {
    if (p >= n) return "a left-out word beyond the input";
  }
  for (const construe::Analysis& a : r.analyses) {
    if (!(a.cost <= 0)) return "a cost above 0 (or NaN)";
    if (a.roots.empty() || a.semspec.empty()) return "an analysis without root or SemSpec";
    std::uint32_t at = 0;
    for (std::uint32_t root : a.roots) {
      const construe::ConstructNode& x = a.tree[root];
      if (x.begin < at || x.end <= x.begin || x.end > n) return "roots overlap or leave the input";
      at = x.end;
    }
    if (r.ok &&
        (a.roots.size() != 1 || a.tree[a.roots[0]].begin != 0 || a.tree[a.roots[0]].end != n)) {
      return "a complete analysis that does not span the input";
    }
    for (const construe::ConstructNode& x : a.tree) {
      if (x.end > n || x.begin >= x.end) return "a node outside the input";
      if (x.candidate >= static_cast<int>(r.candidates.size()))
        return "a leaf without its candidate";
    }
  }
  return "";
}

struct Timed {
  AnalysisResult result;
  double ms = 0;
};

Timed timed(Analyzer& a, const std::string& s) {
  auto t0 = std::chrono::steady_clock::now();
  Timed out{a.analyze(s), 0};
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// The time an analysis may take: its own timeout, plus slack for a loaded machine and
// sanitizer builds.
double ceiling_ms(const AnalyzerOptions& o) {
  return o.timeout_ms + 3000.0;
}

std::string repeat(const std::string& piece, std::size_t times) {
  std::string out;
  for (std::size_t i = 0; i < times; ++i)
    out += piece;
  return out;
}

}  // namespace

TEST_CASE("200 words are refused by default and bounded when allowed", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  const std::string words = repeat("the blue box near ", 50);  // 200 words
  Analyzer standard(t);
  Timed r = timed(standard, words);
  CHECK(r.result.tokens.size() == 200);
  CHECK(r.result.error == "the input has 200 tokens; the limit is 64 (--max-words)");
  CHECK(r.result.analyses.empty());
  CHECK(r.ms < 100);

  AnalyzerOptions wide;
  wide.max_words = 256;
  wide.timeout_ms = 500;
  // 50 stacked attachments and no verb: a search with few unifications to spend runs into
  // that limit however fast the machine (with the default budget it may finish in time).
  wide.max_unifications = 2000;
  Analyzer allowed(t, wide);
  r = timed(allowed, words);
  INFO(r.result.error);
  CHECK(insanity(r.result).empty());
  CHECK(r.ms < ceiling_ms(wide));
  CHECK((r.result.partial || !r.result.error.empty()));
  // The limit it ran into is in the record: a cover found in time is not the best cover.
  CHECK_FALSE(r.result.stopped_by.empty());
}

TEST_CASE("analyzer options out of range are refused by name", "[analyzer][limits]") {
  AnalyzerOptions o;
  CHECK(construe::check_options(o).empty());
  o.max_words = -1;  // once meant "no limit"
  CHECK(construe::check_options(o) == "--max-words must be between 1 and 1000, got -1");
  o = {};
  o.max_words = 60000;
  CHECK(construe::check_options(o) == "--max-words must be between 1 and 1000, got 60000");
  o = {};
  o.timeout_ms = -5;
  CHECK(construe::check_options(o) == "--timeout must be between 0 and 600000, got -5");
  o = {};
  o.num_analyses = -2;
  CHECK(construe::check_options(o) == "--n must be between 0 and 1000, got -2");
}

TEST_CASE("1000 words with the word limit at its ceiling stay bounded", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  AnalyzerOptions wide;
  wide.max_words = construe::kMaxWordsCeiling;
  wide.timeout_ms = 50;  // well under what 1000 words take on an idle machine (~250 ms)
  Analyzer a(*analyzer_test::comp_robots(), wide);
  // The chart for 1000 words is counted before it is made (kMaxChartBytes); the deadline is
  // checked in the chart, in drawing analyses and in the partial cover.
  Timed r = timed(a, repeat("the box ", 500));
  INFO(r.result.error);
  CHECK(r.result.tokens.size() == 1000);
  CHECK(insanity(r.result).empty());
  CHECK_FALSE(r.result.stopped_by.empty());
  CHECK(r.ms < ceiling_ms(wide));
}

TEST_CASE("10,000 characters: one word, many words, glued punctuation", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  Analyzer a(t);
  Timed one = timed(a, std::string(10000, 'x'));  // one unknown word
  CHECK(one.result.tokens.size() == 1);
  REQUIRE(one.result.unknown_words.size() == 1);
  CHECK(construe::unknown_word_messages(one.result).front().size() > 10000);
  CHECK(insanity(one.result).empty());
  CHECK(one.ms < ceiling_ms(a.options()));

  Timed many = timed(a, repeat("move ", 2000));
  CHECK(many.result.error == "the input has 2000 tokens; the limit is 64 (--max-words)");
  Timed marks = timed(a, std::string(10000, '!'));  // every mark is its own token
  CHECK(marks.result.tokens.size() == 10000);
  CHECK(marks.result.error.find("--max-words") != std::string::npos);
  CHECK(many.ms + marks.ms < 1000);
}

TEST_CASE("only punctuation gives a sane partial result", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Analyzer a(*analyzer_test::comp_robots());
  for (const char* s : {"! , ? .", "!!!???", ",", "?!"}) {
    AnalysisResult r = a.analyze(s);
    INFO(s << ": " << r.error);
    CHECK(r.error.empty());
    CHECK(r.unknown_words.empty());  // compRobots has lexical constructions for , . ! ?
    CHECK((r.ok || r.partial));      // a lone mark is a Word, and so a whole utterance
    CHECK(insanity(r).empty());
    for (const construe::Token& tok : r.tokens)
      CHECK(tok.kind == construe::Token::Kind::Punctuation);
  }
}

TEST_CASE("invalid UTF-8 and control characters are refused by name and offset",
          "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Analyzer a(*analyzer_test::comp_robots());
  struct Bad {
    std::string text, error;
  };
  for (const Bad& b : {Bad{"move \xff to", "(at byte 5)"}, Bad{"\x80", "(at byte 0)"},
                       Bad{"box \xc3", "(at byte 4)"},             // truncated sequence
                       Bad{"a \xc0\xaf", "(at byte 2)"},           // overlong '/'
                       Bad{"x \xed\xa0\x80", "(at byte 2)"},       // a UTF-16 surrogate
                       Bad{"\xf4\x90\x80\x80", "(at byte 0)"}}) {  // beyond U+10FFFF
    AnalysisResult r = a.analyze(b.text);
    INFO(r.error);
    CHECK(r.error.find("not valid UTF-8") != std::string::npos);
    CHECK(r.error.find(b.error) != std::string::npos);
    CHECK(r.analyses.empty());
  }
  AnalysisResult control = a.analyze(std::string("move\x01to"));
  CHECK_FALSE(control.error.empty());
  CHECK(control.analyses.empty());
}

TEST_CASE("accents and ñ survive tokenizing and case folding", "[analyzer][limits]") {
  auto tokens = construe::tokenize("¡Muévete, ROBOT1, a la caja Ñandú 2.5!");
  REQUIRE(tokens);
  std::vector<std::string> texts;
  for (const construe::Token& tok : tokens.value())
    texts.push_back(tok.text);
  CHECK(texts == std::vector<std::string>{"¡", "Muévete", ",", "ROBOT1", ",", "a", "la", "caja",
                                          "Ñandú", "2.5", "!"});
  CHECK(tokens.value()[9].kind == construe::Token::Kind::Number);
  CHECK(construe::text::fold_case("ÑANDÚ MUÉVETE") == "ñandú muévete");
}

TEST_CASE("every word unknown: each reported by name and position", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Analyzer a(*analyzer_test::comp_robots());
  AnalysisResult r = a.analyze("blorp zib quux frob");
  CHECK(r.error.empty());
  CHECK(r.unknown_words == std::vector<std::uint32_t>{0, 1, 2, 3});
  CHECK(construe::unknown_word_messages(r) ==
        std::vector<std::string>{
            "unknown word 'blorp' at position 1", "unknown word 'zib' at position 2",
            "unknown word 'quux' at position 3", "unknown word 'frob' at position 4"});
  CHECK(insanity(r).empty());
  AnalysisResult mixed = a.analyze("move the blorp");
  REQUIRE(construe::unknown_word_messages(mixed).size() == 1);
  CHECK(construe::unknown_word_messages(mixed).front() == "unknown word 'blorp' at position 3");
  CHECK(mixed.partial);  // the known words are still analysed
}

TEST_CASE("empty input is a clear error", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  Analyzer a(*analyzer_test::comp_robots());
  for (const char* s : {"", "   ", "\t \n "}) {
    AnalysisResult r = a.analyze(s);
    CHECK(r.error == "the input has no words");
    CHECK(r.analyses.empty());
    CHECK_FALSE(r.ok);
  }
}

TEST_CASE("a very ambiguous long sentence is analysed within its limits", "[analyzer][limits]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  // Twelve stacked PP attachments: the number of trees grows like the Catalan numbers.
  const std::string s = "robot1, move to the box" + repeat(" near the box", 12) + "!";
  Analyzer a(t);
  Timed r = timed(a, s);
  INFO(r.result.error);
  CHECK(r.result.ok);
  CHECK(insanity(r.result).empty());
  CHECK(r.ms < ceiling_ms(a.options()));
  CHECK(r.result.stats.items <= a.options().max_items);

  // Each limit, set low, stops the search with an error that names it.
  struct Limit {
    AnalyzerOptions options;
    std::string names, stopped_by;
  };
  std::vector<Limit> limits(3);
  limits[0].options.timeout_ms = 0;
  limits[0].names = "--timeout";
  limits[0].stopped_by = "timeout";
  limits[1].options.max_items = 200;
  limits[1].names = "--max-items";
  limits[1].stopped_by = "max-items";
  limits[2].options.max_unifications = 20;
  limits[2].names = "unifications";
  limits[2].stopped_by = "max-unifications";
  for (const Limit& l : limits) {
    Analyzer limited(t, l.options);
    Timed x = timed(limited, s);
    INFO(l.names << ": " << x.result.error);
    CHECK(x.result.error.find(l.names) != std::string::npos);
    CHECK(x.result.stopped_by == l.stopped_by);
    CHECK_FALSE(x.result.ok);
    CHECK(insanity(x.result).empty());
    CHECK(x.ms < ceiling_ms(l.options));
  }
}

TEST_CASE("seeded random mutations of the corpus never crash the analyzer",
          "[analyzer][limits][fuzz]") {
  SKIP_WITHOUT_COMP_ROBOTS();
  const Table& t = *analyzer_test::comp_robots();
  std::vector<std::string> seeds = analyzer_test::icsi_sentences();
  seeds.emplace_back("robot1, muévete a la caja azul!");
  AnalyzerOptions o;
  o.timeout_ms = 200;
  Analyzer a(t, o);
  std::mt19937 rng(20240607);
  const std::string alphabet =
      " ,.!?ab\xc3\xb1\xff\x01"
      "1234567890";
  std::size_t errors = 0, analysed = 0;
  std::vector<std::string> failures;
  for (int i = 0; i < 600; ++i) {
    std::string s = seeds[rng() % seeds.size()];
    for (int edits = 1 + static_cast<int>(rng() % 4); edits > 0 && !s.empty(); --edits) {
      std::size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0:
          s[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          s.erase(at, 1 + rng() % 3);
          break;
        case 2:
          s.insert(at, seeds[rng() % seeds.size()].substr(0, rng() % 12));
          break;
        default:
          s.insert(at, 1, static_cast<char>(rng() % 256));
          break;
      }
    }
    AnalysisResult r = a.analyze(s);
    errors += !r.error.empty();
    analysed += r.ok || r.partial;
    if (std::string why = insanity(r); !why.empty()) failures.push_back("'" + s + "': " + why);
  }
  INFO(failures.size() << " insane results; first: " << (failures.empty() ? "" : failures.front()));
  CHECK(failures.empty());
  CHECK(analysed > 100);  // the mutations must still reach the search
  CHECK(errors > 10);     // and some of them the error paths
}
