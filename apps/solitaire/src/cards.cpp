// Cards and piles: short names, ordinals, typed indices, pile access.
#include <limits>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

namespace {

constexpr std::string_view kSuitLetters = "CDHS";
constexpr std::array<std::string_view, kRanks> kRankNames = {"A", "2", "3",  "4", "5", "6", "7",
                                                             "8", "9", "10", "J", "Q", "K"};

}  // namespace

Card card_of_ordinal(int ordinal) {
  return {static_cast<Suit>(ordinal / kRanks), static_cast<Rank>(ordinal % kRanks + 1)};
}

std::string short_name(Card c) {
  if (value(c.rank) < 1 || value(c.rank) > kRanks || index(c.suit) > 3) return "??";
  std::string name(kRankNames[static_cast<std::size_t>(value(c.rank) - 1)]);
  name += kSuitLetters[static_cast<std::size_t>(index(c.suit))];
  return name;
}

std::optional<Card> parse_card(std::string_view name) {
  if (name.size() < 2 || name.size() > 3) return std::nullopt;
  const std::size_t suit = kSuitLetters.find(name.back());
  if (suit == std::string_view::npos) return std::nullopt;
  const std::string_view rank = name.substr(0, name.size() - 1);
  for (std::size_t r = 0; r < kRankNames.size(); ++r) {
    if (kRankNames[r] == rank) {
      return Card{static_cast<Suit>(suit), static_cast<Rank>(r + 1)};
    }
  }
  return std::nullopt;
}

std::optional<ColumnIndex> ColumnIndex::make(int column) {
  if (column < 0 || column >= kColumns) return std::nullopt;
  return ColumnIndex{static_cast<std::uint8_t>(column)};
}

const Pile& pile(const State& s, PileRef p) {
  switch (p.kind) {
    case PileKind::stock:
      return s.stock;
    case PileKind::waste:
      return s.waste;
    case PileKind::foundation:
      return s.foundations.at(p.index);
    case PileKind::tableau:
      break;
  }
  return s.tableau.at(p.index);
}

Pile& pile(State& s, PileRef p) {
  return const_cast<Pile&>(pile(static_cast<const State&>(s), p));
}

std::string pile_id(PileRef p) {
  switch (p.kind) {
    case PileKind::stock:
      return "stock";
    case PileKind::waste:
      return "waste";
    case PileKind::foundation:
      if (p.index < 4) return std::string("foundation:") + kSuitLetters[p.index];
      break;
    case PileKind::tableau:
      if (p.index < kColumns) return "column:" + std::to_string(p.index + 1);
      break;
  }
  return "?";
}

std::optional<PileRef> parse_pile_id(std::string_view id) {
  if (id == "stock") return stock_pile();
  if (id == "waste") return waste_pile();
  constexpr std::string_view kFoundation = "foundation:", kColumn = "column:";
  if (id.size() == kFoundation.size() + 1 && id.substr(0, kFoundation.size()) == kFoundation) {
    const std::size_t suit = kSuitLetters.find(id.back());
    if (suit != std::string_view::npos) return foundation_pile(static_cast<Suit>(suit));
  }
  if (id.size() == kColumn.size() + 1 && id.substr(0, kColumn.size()) == kColumn) {
    const char digit = id.back();
    if (digit >= '1' && digit <= '7')
      return column_pile(ColumnIndex{static_cast<std::uint8_t>(digit - '1')});
  }
  return std::nullopt;
}

std::string_view refusal_name(Refusal r) {
  switch (r) {
    case Refusal::empty_pile:
      return "empty_pile";
    case Refusal::no_such_cards:
      return "no_such_cards";
    case Refusal::card_face_down:
      return "card_face_down";
    case Refusal::not_on_top:
      return "not_on_top";
    case Refusal::already_face_up:
      return "already_face_up";
    case Refusal::same_pile:
      return "same_pile";
    case Refusal::not_a_target:
      return "not_a_target";
    case Refusal::not_alternating_colour:
      return "not_alternating_colour";
    case Refusal::not_one_lower:
      return "not_one_lower";
    case Refusal::only_king_on_empty:
      return "only_king_on_empty";
    case Refusal::wrong_suit:
      return "wrong_suit";
    case Refusal::not_next_rank:
      return "not_next_rank";
  }
  return "unknown";
}

}  // namespace construe::solitaire
