// What the dialog asks of a layout: where a card is, what can move, what is free, who won.
#include <algorithm>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

namespace {

// Every pile in a fixed order: stock, waste, foundations by suit, columns left to right.
std::vector<PileRef> all_piles() {
  std::vector<PileRef> piles = {stock_pile(), waste_pile()};
  for (Suit suit : kSuits)
    piles.push_back(foundation_pile(suit));
  for (std::uint8_t c = 0; c < kColumns; ++c)
    piles.push_back(column_pile(ColumnIndex{c}));
  return piles;
}

// The targets a card can go to: foundations first, then columns.
std::vector<PileRef> targets() {
  std::vector<PileRef> piles;
  for (Suit suit : kSuits)
    piles.push_back(foundation_pile(suit));
  for (std::uint8_t c = 0; c < kColumns; ++c)
    piles.push_back(column_pile(ColumnIndex{c}));
  return piles;
}

void add_if_legal(const State& s, const Move& m, std::vector<Move>& out) {
  if (!check(s, m)) out.push_back(m);
}

}  // namespace

std::optional<Location> locate(const State& s, Card c) {
  for (PileRef ref : all_piles()) {
    const Pile& p = pile(s, ref);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i].card == c) return Location{ref, i, p[i].face_up};
    }
  }
  return std::nullopt;
}

std::vector<Move> legal_moves(const State& s) {
  std::vector<Move> moves;
  add_if_legal(s, draw_move(), moves);
  for (std::uint8_t c = 0; c < kColumns; ++c)
    add_if_legal(s, turn_over_move({c}), moves);
  const std::vector<PileRef> to = targets();
  for (PileRef from : all_piles()) {
    if (from.kind == PileKind::stock) continue;
    const std::size_t size = pile(s, from).size();
    const std::size_t most = from.kind == PileKind::tableau ? size : std::min<std::size_t>(size, 1);
    for (std::size_t count = 1; count <= most; ++count) {
      for (PileRef target : to) {
        add_if_legal(s, cards_move(from, target, static_cast<int>(count)), moves);
      }
    }
  }
  return moves;
}

std::vector<Card> movable_cards(const State& s) {
  std::vector<Card> cards;
  for (const Move& m : legal_moves(s)) {
    if (m.kind != MoveKind::move_cards) continue;
    const Pile& from = pile(s, m.from);
    const Card c = from[from.size() - m.count].card;
    if (std::find(cards.begin(), cards.end(), c) == cards.end()) cards.push_back(c);
  }
  return cards;
}

std::optional<ColumnIndex> column_with_top(const State& s, Card c) {
  for (std::uint8_t i = 0; i < kColumns; ++i) {
    const Pile& p = s.tableau[i];
    if (!p.empty() && p.back().card == c) return ColumnIndex{i};
  }
  return std::nullopt;
}

bool is_free(const State& s, Card c) {
  const Result<Move, Refusal> m = move_of_card(s, c, foundation_pile(c.suit));
  return m.has_value() && !check(s, m.value());
}

bool is_won(const State& s) {
  for (const Pile& f : s.foundations) {
    if (f.size() != static_cast<std::size_t>(kRanks)) return false;
  }
  return true;
}

}  // namespace construe::solitaire
