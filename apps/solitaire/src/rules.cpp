// The move rules: check() names the first rule a move breaks, apply() carries a legal move out.
#include <algorithm>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

namespace {

// Whether `upper` may lie on `lower` in a column: other colour, one rank lower.
std::optional<Refusal> column_fit(Card lower, Card upper) {
  if (colour(lower) == colour(upper)) return Refusal::not_alternating_colour;
  if (value(upper.rank) + 1 != value(lower.rank)) return Refusal::not_one_lower;
  return std::nullopt;
}

std::optional<Refusal> check_draw(const State& s) {
  if (s.stock.empty() && s.waste.empty()) return Refusal::empty_pile;
  return std::nullopt;
}

std::optional<Refusal> check_turn_over(const State& s, PileRef column) {
  if (column.kind != PileKind::tableau || column.index >= kColumns) return Refusal::not_a_target;
  const Pile& p = pile(s, column);
  if (p.empty()) return Refusal::empty_pile;
  if (p.back().face_up) return Refusal::already_face_up;
  return std::nullopt;
}

// The moving cards themselves: there, face up, and a run when there are several.
std::optional<Refusal> check_source(const Pile& from, PileKind kind, std::size_t count) {
  if (from.empty()) return Refusal::empty_pile;
  if (count == 0 || count > from.size()) return Refusal::no_such_cards;
  if (kind == PileKind::stock) return Refusal::card_face_down;
  if (count > 1 && kind != PileKind::tableau) return Refusal::not_on_top;
  const std::size_t first = from.size() - count;
  for (std::size_t i = first; i < from.size(); ++i) {
    if (!from[i].face_up) return Refusal::card_face_down;
    if (i > first) {
      if (auto bad = column_fit(from[i - 1].card, from[i].card)) return bad;
    }
  }
  return std::nullopt;
}

std::optional<Refusal> check_onto_foundation(const Pile& to, Suit own, Card moving,
                                             std::size_t count) {
  if (count > 1) return Refusal::not_on_top;
  if (moving.suit != own) return Refusal::wrong_suit;
  const int next = to.empty() ? value(Rank::ace) : value(to.back().card.rank) + 1;
  if (value(moving.rank) != next) return Refusal::not_next_rank;
  return std::nullopt;
}

std::optional<Refusal> check_onto_column(const Pile& to, Card moving) {
  if (to.empty()) {
    if (moving.rank != Rank::king) return Refusal::only_king_on_empty;
    return std::nullopt;
  }
  if (!to.back().face_up) return Refusal::card_face_down;
  return column_fit(to.back().card, moving);
}

bool valid_ref(PileRef p) {
  switch (p.kind) {
    case PileKind::stock:
    case PileKind::waste:
      return p.index == 0;
    case PileKind::foundation:
      return p.index < 4;
    case PileKind::tableau:
      return p.index < kColumns;
  }
  return false;
}

std::optional<Refusal> check_cards(const State& s, const Move& m) {
  if (!valid_ref(m.from) || !valid_ref(m.to)) return Refusal::not_a_target;
  if (m.from == m.to) return Refusal::same_pile;
  if (m.to.kind == PileKind::stock || m.to.kind == PileKind::waste) return Refusal::not_a_target;
  const Pile& from = pile(s, m.from);
  if (auto bad = check_source(from, m.from.kind, m.count)) return bad;
  const Card moving = from[from.size() - m.count].card;
  const Pile& to = pile(s, m.to);
  if (m.to.kind == PileKind::foundation) {
    return check_onto_foundation(to, static_cast<Suit>(m.to.index), moving, m.count);
  }
  return check_onto_column(to, moving);
}

void do_draw(State& s) {
  if (s.stock.empty()) {  // the waste, turned over, becomes the stock
    for (auto it = s.waste.rbegin(); it != s.waste.rend(); ++it) {
      s.stock.push_back({it->card, false});
    }
    s.waste.clear();
    return;
  }
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(s.draw), s.stock.size());
  for (std::size_t i = 0; i < n; ++i) {
    s.waste.push_back({s.stock.back().card, true});
    s.stock.pop_back();
  }
}

void do_move_cards(State& s, const Move& m) {
  Pile& from = pile(s, m.from);
  Pile& to = pile(s, m.to);
  const auto first = from.end() - m.count;
  to.insert(to.end(), first, from.end());
  from.erase(first, from.end());
}

}  // namespace

std::optional<Refusal> check(const State& s, const Move& m) {
  switch (m.kind) {
    case MoveKind::draw:
      return check_draw(s);
    case MoveKind::turn_over:
      return check_turn_over(s, m.from);
    case MoveKind::move_cards:
      break;
  }
  return check_cards(s, m);
}

Result<State, Refusal> apply(const State& s, const Move& m) {
  if (auto bad = check(s, m)) return failure(*bad);
  State next = s;
  switch (m.kind) {
    case MoveKind::draw:
      do_draw(next);
      break;
    case MoveKind::turn_over:
      pile(next, m.from).back().face_up = true;
      break;
    case MoveKind::move_cards:
      do_move_cards(next, m);
      break;
  }
  return next;
}

Result<Move, Refusal> move_of_card(const State& s, Card c, PileRef to) {
  const std::optional<Location> where = locate(s, c);
  if (!where) return failure(Refusal::no_such_cards);
  if (!where->face_up) return failure(Refusal::card_face_down);
  const std::size_t above = pile(s, where->pile).size() - where->position;
  if (where->pile.kind != PileKind::tableau && above > 1) return failure(Refusal::not_on_top);
  return cards_move(where->pile, to, static_cast<int>(above));
}

}  // namespace construe::solitaire
