// Lexical lookup (ecg-language.md section 11.1): for each token, the lexical constructions
// it can be — by orth, through the word-form dictionary and the tokens, as a number — each
// with its precomputed feature structure in the table. Unknown words get the grammar's
// UNKNOWN-ITEM construction.
#pragma once

#include <string>
#include <vector>

#include "construe/lexicon/tokenizer.hpp"
#include "construe/table/table.hpp"

namespace construe {

struct LexicalCandidate {
  std::uint32_t begin = 0, end = 0;  // token span; two tokens for a `w1_w2` dictionary form
  ConstructionIndex construction = format::kNone;
  std::uint32_t nodes_begin = 0, nodes_count = 0;  // its feature structure in the table
  std::uint32_t value_node = format::kNone;        // a number: the node taking its digits
  std::string value;                               // the digits
  std::uint32_t entry = format::kNone;             // lexical entry (token + inflection)
  std::string lemma, inflection;                   // for display
  bool unknown = false;                            // the UNKNOWN-ITEM fallback
  bool folded = false;                             // found after folding case
};

struct Lexicalized {
  std::vector<std::vector<LexicalCandidate>> by_start;  // candidates starting at each token
  std::vector<std::uint32_t> unknown;                   // positions of unknown words
};

Lexicalized lexicalize(const Table& table, const std::vector<Token>& tokens);
// The same into `out`, whose lists keep their capacity (an analyzer reuses one per sentence).
void lexicalize(const Table& table, const std::vector<Token>& tokens, Lexicalized& out);

}  // namespace construe
