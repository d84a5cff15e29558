// Whether a state could arise in a game, its 66-byte snapshot, and play with undo.
#include <bitset>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

namespace {

constexpr std::uint8_t kFaceUpBit = 0x80;
constexpr std::size_t kPiles = 13;

Result<void, Error> fail(std::string message) {
  return failure(Error{std::move(message)});
}

std::string column_name(std::size_t c) {
  return "column " + std::to_string(c + 1);
}

Result<void, Error> check_cards_once(const State& s) {
  std::bitset<kDeckSize> seen;
  std::size_t total = 0;
  auto count = [&](const Pile& p) -> std::optional<std::string> {
    for (const PlacedCard& pc : p) {
      if (value(pc.card.rank) < 1 || value(pc.card.rank) > kRanks || index(pc.card.suit) > 3) {
        return std::string("a card that is not in the deck");
      }
      const int o = ordinal(pc.card);
      if (seen.test(static_cast<std::size_t>(o))) return short_name(pc.card) + " appears twice";
      seen.set(static_cast<std::size_t>(o));
      ++total;
    }
    return std::nullopt;
  };
  std::optional<std::string> bad = count(s.stock);
  if (!bad) bad = count(s.waste);
  for (const Pile& f : s.foundations) {
    if (!bad) bad = count(f);
  }
  for (const Pile& c : s.tableau) {
    if (!bad) bad = count(c);
  }
  if (bad) return fail(*bad);
  if (total != kDeckSize) {
    return fail("the layout holds " + std::to_string(total) + " cards, not 52");
  }
  return boost::outcome_v2::success();
}

Result<void, Error> check_column(const Pile& p, std::size_t c) {
  std::size_t down = 0;
  while (down < p.size() && !p[down].face_up)
    ++down;
  if (down > c) {
    return fail(column_name(c) + " has " + std::to_string(down) +
                " face-down cards; the deal leaves at most " + std::to_string(c));
  }
  for (std::size_t i = down; i < p.size(); ++i) {
    if (!p[i].face_up) return fail(column_name(c) + " has a face-down card above a face-up one");
    if (i == down) continue;
    const Card lower = p[i - 1].card, upper = p[i].card;
    if (colour(lower) == colour(upper) || value(upper.rank) + 1 != value(lower.rank)) {
      return fail(column_name(c) + ": " + short_name(upper) + " cannot lie on " +
                  short_name(lower));
    }
  }
  return boost::outcome_v2::success();
}

Result<void, Error> check_faces_and_order(const State& s) {
  for (const PlacedCard& pc : s.stock) {
    if (pc.face_up) return fail("the stock holds a face-up card");
  }
  for (const PlacedCard& pc : s.waste) {
    if (!pc.face_up) return fail("the waste holds a face-down card");
  }
  if (s.stock.size() + s.waste.size() > kDeckSize - 28) {
    return fail("stock and waste hold more than the 24 cards the deal leaves");
  }
  for (std::size_t f = 0; f < s.foundations.size(); ++f) {
    const Pile& p = s.foundations[f];
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Card want{static_cast<Suit>(f), static_cast<Rank>(i + 1)};
      if (!p[i].face_up || !(p[i].card == want)) {
        return fail("the foundation of " + std::string(1, "CDHS"[f]) + " must hold " +
                    short_name(want) + " face up at position " + std::to_string(i + 1));
      }
    }
  }
  for (std::size_t c = 0; c < s.tableau.size(); ++c) {
    if (auto r = check_column(s.tableau[c], c); !r) return r;
  }
  return boost::outcome_v2::success();
}

// The piles in snapshot order; S is State or const State.
template <class S>
auto piles_in_order(S& s) {
  return std::array<decltype(&s.stock), kPiles>{
      &s.stock,          &s.waste,      &s.foundations[0], &s.foundations[1], &s.foundations[2],
      &s.foundations[3], &s.tableau[0], &s.tableau[1],     &s.tableau[2],     &s.tableau[3],
      &s.tableau[4],     &s.tableau[5], &s.tableau[6]};
}

}  // namespace

Result<void, Error> validate(const State& s) {
  if (s.draw != DrawCount::one && s.draw != DrawCount::three) {
    return fail("the draw count must be 1 or 3");
  }
  if (auto r = check_cards_once(s); !r) return r;
  return check_faces_and_order(s);
}

Snapshot snapshot(const State& s) {
  Snapshot snap;
  snap.bytes[0] = static_cast<std::uint8_t>(s.draw);
  std::size_t next = 1 + kPiles;
  const auto piles = piles_in_order(s);
  for (std::size_t i = 0; i < kPiles; ++i) {
    snap.bytes[1 + i] = static_cast<std::uint8_t>(piles[i]->size());
    for (const PlacedCard& pc : *piles[i]) {
      if (next >= snap.bytes.size()) break;  // an invalid state; restore() refuses the result
      const auto o = static_cast<std::uint8_t>(ordinal(pc.card));
      snap.bytes[next++] = pc.face_up ? static_cast<std::uint8_t>(o | kFaceUpBit) : o;
    }
  }
  return snap;
}

Result<State, Error> restore(const Snapshot& snap) {
  State s;
  s.draw = static_cast<DrawCount>(snap.bytes[0]);
  std::size_t total = 0;
  for (std::size_t i = 0; i < kPiles; ++i)
    total += snap.bytes[1 + i];
  if (total != kDeckSize) return failure(Error{"a snapshot must hold 52 cards"});
  std::size_t next = 1 + kPiles;
  const auto piles = piles_in_order(s);
  for (std::size_t i = 0; i < kPiles; ++i) {
    Pile& p = *piles[i];
    for (std::size_t k = 0; k < snap.bytes[1 + i]; ++k) {
      const std::uint8_t b = snap.bytes[next++];
      const int o = b & static_cast<std::uint8_t>(~kFaceUpBit);
      if (o >= kDeckSize) return failure(Error{"a snapshot byte names no card"});
      p.push_back({card_of_ordinal(o), (b & kFaceUpBit) != 0});
    }
  }
  if (auto r = validate(s); !r) return failure(r.error());
  return s;
}

Game new_game(std::uint64_t seed, DrawCount draw) {
  return Game{deal(seed, draw), {}};
}

std::optional<Refusal> play(Game& g, const Move& m) {
  Result<State, Refusal> next = apply(g.state, m);
  if (!next) return next.error();
  g.history.push_back(snapshot(g.state));
  g.state = std::move(next.value());
  return std::nullopt;
}

bool undo(Game& g) {
  if (g.history.empty()) return false;
  Result<State, Error> earlier = restore(g.history.back());
  if (!earlier) return false;  // only snapshots of valid states are recorded
  g.state = std::move(earlier.value());
  g.history.pop_back();
  return true;
}

}  // namespace construe::solitaire
