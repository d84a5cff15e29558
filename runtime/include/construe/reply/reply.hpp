// The reply stage: what the solver has to say (solver/phrase.hpp) in the words of the
// grammar's reply file (docs/replies.md), which ecgc compiled into the table's Replies
// section. The stage knows no language: every word, order and agreement comes from there.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "construe/outcome_kinds.hpp"
#include "construe/solver/phrase.hpp"
#include "construe/table/table.hpp"

namespace construe::reply {

// One entry's text and the features it is chosen by (sorted).
struct Variant {
  std::vector<std::string> features;
  std::string text;
  std::vector<outcome::WordingPiece> pieces;  // wordings only
};

// The choices for one key: the variant whose features all hold, and most of them, wins.
using Choices = std::vector<Variant>;

struct Replies {
  std::array<Choices, outcome::kKindCount> wordings;
  // By entry class (outcome::kEntryClasses), then key.
  std::array<std::map<std::string, Choices, std::less<>>, outcome::kEntryClasses.size()> words;
  std::map<std::string, std::string, std::less<>> genders;  // noun -> gender
  std::vector<std::string> order;                           // of a description's parts
  bool empty() const;
};

// The table's replies; empty when it has none (a grammar without a reply file).
Replies load_replies(const Table& table);

// The phrases, one sentence each, in words: "Which red box do you mean: box3 or box4?".
// Without replies, each phrase is its kind's name ("clarify").
std::string render(const Replies& replies, const std::vector<solver::Phrase>& said);

// The plain entry (no features) of `entry_class` for `key`: `word(r, "heading", "north")`;
// empty when the file has none.
std::string word(const Replies& replies, std::string_view entry_class, std::string_view key);

// The words a description picks out, without an article: "small red box near the green box"
// ("caja roja pequeña cerca de la caja verde"); a referent is its name.
std::string describe(const Replies& replies, const solver::ObjectDescriptor& d);

}  // namespace construe::reply
