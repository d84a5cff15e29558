// The reference analyzer, for differential testing of the fast one (analyzer.hpp), the way
// RE2 checks its engines against each other. It is deliberately simple and exhaustive and
// shares no search code with chart.cpp and derive.cpp: no packing, no prediction, no beam,
// no restriction. For every span, shortest first, it enumerates every analysis of every
// construction over that span — complete instances and partial ones (some constituents
// filled, the rest still open) — and unifies each one's full feature structure as soon as
// it is built, dropping those that clash. An analysis is the tree of construction
// instances; its score is the fast analyzer's (docs/analyzer.md): the sum of the local and
// expansion log-probabilities of every filled constituent and the omission log-probability
// of every constituent left out. A unary chain may not pass through the same construction
// twice over the same span (there would be infinitely many analyses otherwise). Which
// constructions may fill a constituent it takes from the table (the filler sets ICSI
// precomputes on canonical instances, ecg-language.md 11.2); word order, omission and every
// unification it decides itself.
//
// Exhaustive means exponential: inputs longer than `max_words`, or whose analyses exceed
// `max_instances`, are refused with an error.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "construe/analyzer/analyzer.hpp"

namespace construe {

struct ReferenceOptions {
  std::size_t max_words = 20;
  std::size_t max_instances = 4'000'000;  // complete and partial instances over all spans
  bool strict_meets = false;              // as AnalyzerOptions::strict_meets
  double multi_root_penalty = 0;          // 0: the prefs file's MULTI_ROOT_PENALTY
};

struct ReferenceResult {
  std::vector<Token> tokens;
  std::vector<LexicalCandidate> candidates;  // what the trees' leaves index
  std::vector<std::uint32_t> unknown_words;
  // Every complete analysis's cost, best first (one entry per distinct tree).
  std::vector<double> costs;
  // The complete analyses whose cost equals the best (within 1e-9), with trees and SemSpecs.
  std::vector<Analysis> best;
  // When there is no complete analysis: the best cover by several roots, scored as the fast
  // analyzer scores its partial analyses; empty when no root covers any span.
  std::vector<Analysis> partial;
  std::size_t instances = 0;  // complete and partial instances built
  std::string error;          // the input was refused, or ""
};

ReferenceResult reference_analyze(const Table& table, const std::vector<Token>& tokens,
                                  const ReferenceOptions& options = {});
ReferenceResult reference_analyze(const Table& table, std::string_view utterance,
                                  const ReferenceOptions& options = {});

}  // namespace construe
