// Best-fit constructional analysis (docs/analyzer.md): an utterance, through the table's
// lexicon, into ranked analyses — each a construction tree over the words and a SemSpec.
//
// The search has two stages. A chart over construction instances on spans, packed by
// (construction, span, which constituents are filled or left out), is built bottom-up with
// left-corner prediction, ordered best-first, with the scores of section 11.3 of
// ecg-language.md. Then analyses are drawn from it best-first (lazy k-best), and each one's
// feature structures are unified on the way; an analysis whose constraints clash is dropped
// and the next best is drawn. So the first analysis returned is the best one that unifies.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "construe/lexicon/lexicon.hpp"
#include "construe/lexicon/tokenizer.hpp"
#include "construe/semspec/semspec.hpp"
#include "construe/table/table.hpp"

namespace construe {

// Bounds on the options (check_options) and on memory: a search never allocates a chart over
// kMaxChartBytes (its (n + 1)^2 cells are counted before they are made).
inline constexpr int kMaxWordsCeiling = 1000;  // the largest max_words accepted
inline constexpr int kMaxTimeoutMs = 600000;   // ten minutes
inline constexpr int kMaxNumAnalyses = 1000;
inline constexpr std::size_t kMaxChartBytes = std::size_t{256} << 20;

// Every tunable of the search, in one place. Zero means "the table's value" where noted.
struct AnalyzerOptions {
  int num_analyses = 0;            // analyses to return; 0: the prefs file's NUM_ANALYSES_RETURNED
  int max_words = 64;              // longer input is refused with a clear error (like ACE's)
  int timeout_ms = 2000;           // the search stops after this long, with a clear error
  std::size_t max_items = 400000;  // chart items; bounds memory
  std::size_t max_unifications = 200000;  // unification attempts while drawing analyses
  std::size_t max_cell_passives = 128;    // the beam: complete instances kept per span
  std::size_t max_cell_actives = 1024;    //   and partial ones
  bool strict_meets = false;              // `a meets b` requires adjacency (ICSI: like `before`)
  bool partial = true;            // when nothing spans the input, return the best multi-root cover
  double multi_root_penalty = 0;  // 0: the prefs file's MULTI_ROOT_PENALTY
  // Analyses, best first, whose SemSpec is built (the rest keep an empty one): a caller that
  // reads only the best analysis's meaning says 1 and saves replaying the others. 0: all.
  int semspecs = 0;
};

// One node of the construction tree.
struct ConstructNode {
  ConstructionIndex construction = format::kNone;
  std::uint32_t begin = 0, end = 0;  // token span
  std::string role;                  // the constituent it fills in its parent ("" at a root)
  std::vector<std::uint32_t> children;
  std::vector<std::string> omitted;  // constituents left out
  int candidate = -1;                // lexical leaves: index into AnalysisResult::candidates
};

struct Analysis {
  double cost = 0;  // natural log of the analysis' probability (closer to 0 is better)
  std::vector<ConstructNode> tree;     // node 0 is the root; several roots in a partial cover
  std::vector<std::uint32_t> roots;    // the roots, left to right (one for a full analysis)
  SemSpec semspec;                     // the first root's meaning graph
  std::vector<SemSpec> root_semspecs;  // a partial cover: one per root
};

struct AnalysisStats {
  std::size_t items = 0, edges = 0, unifications = 0, failed_unifications = 0;
  double microseconds = 0;
};

struct AnalysisResult {
  std::vector<Token> tokens;
  std::vector<LexicalCandidate> candidates;  // the lexical items the trees' leaves use
  bool ok = false;                           // a complete analysis spans the input
  bool partial = false;                      // the best multi-root cover is returned instead
  std::vector<Analysis> analyses;            // best first
  std::vector<std::uint32_t> unknown_words;  // token positions
  std::vector<std::uint32_t> left_out;       // positions no multi-word root covers
  std::string error;  // why there is no analysis at all (limits, bad input), or ""
  // No analysis because no construction covers any part of the input: the input was read
  // and the search ran to its end (the error says so in words); not a fault of the input.
  bool uncovered = false;
  // The limit that cut the search short ("timeout", "max-items", "max-unifications",
  // "chart-memory"), or "" when it ran to its end. Analyses may still be there (the best
  // found in time, so not surely the best there is): the record says so.
  std::string stopped_by;
  AnalysisStats stats;
};

// Why the options cannot be used ("--max-words must be between 1 and 1000, got -1"), or "".
std::string check_options(const AnalyzerOptions& options);

class Analyzer {
 public:
  explicit Analyzer(const Table& table, AnalyzerOptions options = {});
  ~Analyzer();
  Analyzer(Analyzer&&) noexcept;
  Analyzer& operator=(Analyzer&&) noexcept;

  AnalysisResult analyze(std::string_view utterance);
  AnalysisResult analyze(const std::vector<Token>& tokens);
  AnalysisResult analyze(std::vector<Token>&& tokens);
  const Table& table() const { return *table_; }
  const AnalyzerOptions& options() const { return options_; }

 private:
  struct Workspace;
  const Table* table_;
  AnalyzerOptions options_;
  std::string options_error_;  // check_options, once
  std::unique_ptr<Workspace> work_;
};

// "unknown word 'blorp' at position 3" messages for a result's unknown words.
std::vector<std::string> unknown_word_messages(const AnalysisResult& r);

}  // namespace construe
