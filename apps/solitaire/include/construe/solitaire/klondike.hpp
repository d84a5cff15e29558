// Klondike solitaire as a plain game model: cards, piles, a deal from a seed, the move rules
// with a typed reason for every refusal, the queries a dialog asks, undo and snapshots.
// It knows no language and no robot: names of cards are the short data form "5H", and the
// words that describe a refusal belong to whoever words the replies (docs/solitaire.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "construe/result.hpp"

namespace construe::solitaire {

using construe::Error;
using construe::failure;
using construe::Result;

// The suits in deck order; a foundation belongs to one suit, in this order.
enum class Suit : std::uint8_t { clubs, diamonds, hearts, spades };
inline constexpr std::array<Suit, 4> kSuits = {Suit::clubs, Suit::diamonds, Suit::hearts,
                                               Suit::spades};

enum class Colour : std::uint8_t { black, red };

enum class Rank : std::uint8_t {
  ace = 1,
  two,
  three,
  four,
  five,
  six,
  seven,
  eight,
  nine,
  ten,
  jack,
  queen,
  king
};
inline constexpr int kRanks = 13;
inline constexpr int kDeckSize = 52;
inline constexpr int kColumns = 7;

inline int value(Rank r) {
  return static_cast<int>(r);
}
inline int index(Suit s) {
  return static_cast<int>(s);
}

struct Card {
  Suit suit = Suit::clubs;
  Rank rank = Rank::ace;
  friend bool operator==(const Card&, const Card&) = default;
};

inline Colour colour(Suit s) {
  return s == Suit::diamonds || s == Suit::hearts ? Colour::red : Colour::black;
}
inline Colour colour(Card c) {
  return colour(c.suit);
}
// 0..51: suit-major, ace first (the deck order before a shuffle).
inline int ordinal(Card c) {
  return index(c.suit) * kRanks + value(c.rank) - 1;
}
// The card of an ordinal in 0..51.
Card card_of_ordinal(int ordinal);

// "AH", "10C", "QS": rank (A, 2..10, J, Q, K) then suit letter (C, D, H, S); "??" for a
// value outside the deck.
std::string short_name(Card c);
// The card of a short name (upper case as short_name writes it), or nothing.
std::optional<Card> parse_card(std::string_view name);

// A card where it lies: face up or face down.
struct PlacedCard {
  Card card;
  bool face_up = false;
  friend bool operator==(const PlacedCard&, const PlacedCard&) = default;
};

// A tableau column, 0..6 (the leftmost is 0). Made only through make() or a literal in range.
struct ColumnIndex {
  std::uint8_t value = 0;
  static std::optional<ColumnIndex> make(int column);
  friend bool operator==(const ColumnIndex&, const ColumnIndex&) = default;
};

enum class PileKind : std::uint8_t { stock, waste, foundation, tableau };

// One pile of the layout. index is the suit's index for a foundation, the column for the
// tableau and 0 for stock and waste; build one with the functions below.
struct PileRef {
  PileKind kind = PileKind::stock;
  std::uint8_t index = 0;
  friend bool operator==(const PileRef&, const PileRef&) = default;
};
inline PileRef stock_pile() {
  return {PileKind::stock, 0};
}
inline PileRef waste_pile() {
  return {PileKind::waste, 0};
}
inline PileRef foundation_pile(Suit s) {
  return {PileKind::foundation, static_cast<std::uint8_t>(index(s))};
}
inline PileRef column_pile(ColumnIndex c) {
  return {PileKind::tableau, c.value};
}

// The pile's identifier in data files: "stock", "waste", "foundation:H" (the suit letter),
// "column:3" (columns numbered 1..7 as the pictures number them).
std::string pile_id(PileRef p);
std::optional<PileRef> parse_pile_id(std::string_view id);

enum class DrawCount : std::uint8_t { one = 1, three = 3 };

using Pile = std::vector<PlacedCard>;  // bottom first: back() is the top card

// The whole layout. Stock cards lie face down, waste and foundation cards face up; in a
// column the face-down cards lie beneath the face-up ones.
struct State {
  Pile stock;
  Pile waste;
  std::array<Pile, 4> foundations;  // by suit index
  std::array<Pile, kColumns> tableau;
  DrawCount draw = DrawCount::one;
  friend bool operator==(const State&, const State&) = default;
};

const Pile& pile(const State& s, PileRef p);
Pile& pile(State& s, PileRef p);

// --- Dealing -------------------------------------------------------------------------------

// A uniform integer in [0, bound) from the generator's raw 64-bit output (rejection sampling),
// the same on every platform, unlike std::uniform_int_distribution. 0 for a bound of 0.
std::uint64_t bounded_draw(std::mt19937_64& gen, std::uint64_t bound);

// The deck shuffled by a Fisher-Yates shuffle over std::mt19937_64 seeded with seed.
std::array<Card, kDeckSize> shuffled_deck(std::uint64_t seed);
// The Klondike deal of shuffled_deck(seed): column i gets i + 1 cards dealt in rows from left
// to right, its top one face up; the other 24 form the stock (the deck's last card on top).
State deal(std::uint64_t seed, DrawCount draw = DrawCount::one);

// --- Moves ---------------------------------------------------------------------------------

enum class MoveKind : std::uint8_t {
  draw,       // stock to waste (one or three cards); an empty stock takes the waste back
  turn_over,  // turn the face-down top card of a column face up
  move_cards  // the top `count` cards of `from` onto `to`
};

struct Move {
  MoveKind kind = MoveKind::draw;
  PileRef from;
  PileRef to;
  std::uint8_t count = 1;
  friend bool operator==(const Move&, const Move&) = default;
};
inline Move draw_move() {
  return {};
}
inline Move turn_over_move(ColumnIndex c) {
  return {MoveKind::turn_over, column_pile(c), column_pile(c), 1};
}
// A count outside 1..255 becomes 0, which check() refuses as no_such_cards.
inline Move cards_move(PileRef from, PileRef to, int count = 1) {
  const int kept = count < 0 || count > 255 ? 0 : count;
  return {MoveKind::move_cards, from, to, static_cast<std::uint8_t>(kept)};
}

// Why a move is refused. The rule is named, never worded: replies word it per language.
enum class Refusal : std::uint8_t {
  empty_pile,              // nothing to move, draw or turn there
  no_such_cards,           // a count of zero, or more cards than the pile holds
  card_face_down,          // the card to move (or the card to move onto) is face down
  not_on_top,              // only the top card leaves the waste or a foundation, or goes to one
  already_face_up,         // turning over a card that is face up
  same_pile,               // from and to are the same pile
  not_a_target,            // nothing is ever put on the stock or the waste
  not_alternating_colour,  // a column card goes on one of the other colour
  not_one_lower,           // a column card goes on the next higher rank
  only_king_on_empty,      // an empty column takes a king (or a run starting with one)
  wrong_suit,              // a foundation takes only its own suit
  not_next_rank,           // a foundation grows from the ace by one rank at a time
};
inline constexpr int kRefusals = 12;
// The enumerator's name ("not_one_lower"): an identifier for data files, not a reply.
std::string_view refusal_name(Refusal r);

// The reason the move is refused in s, or nothing when it is legal.
std::optional<Refusal> check(const State& s, const Move& m);
// The state after a legal move, or the refusal.
Result<State, Refusal> apply(const State& s, const Move& m);
// The move of a card and every card above it onto a pile, where the card lies in s.
Result<Move, Refusal> move_of_card(const State& s, Card c, PileRef to);

// --- Queries -------------------------------------------------------------------------------

struct Location {
  PileRef pile;
  std::size_t position = 0;  // 0 is the bottom of the pile
  bool face_up = false;
  friend bool operator==(const Location&, const Location&) = default;
};
// Where the card lies; nothing only in a state that lacks it.
std::optional<Location> locate(const State& s, Card c);
// Every legal move in s: draw, turn-overs, then card moves by source pile.
std::vector<Move> legal_moves(const State& s);
// The cards a legal move can pick up (the lowest card of each moving run), each once, in
// the order of legal_moves().
std::vector<Card> movable_cards(const State& s);
// The column whose top card c is (face up or down), if any.
std::optional<ColumnIndex> column_with_top(const State& s, Card c);
// Whether c can go to its foundation now.
bool is_free(const State& s, Card c);
// Every card on its foundation.
bool is_won(const State& s);

// --- Snapshots and undo --------------------------------------------------------------------

// The whole state in 66 bytes: draw count, the 13 pile sizes (stock, waste, foundations by
// suit, columns), then each card as ordinal | 0x80 when face up, pile by pile, bottom first.
struct Snapshot {
  std::array<std::uint8_t, 1 + 13 + kDeckSize> bytes{};
  friend bool operator==(const Snapshot&, const Snapshot&) = default;
};
// s must be valid (validate() passes).
Snapshot snapshot(const State& s);
// The state of a snapshot, checked as validate() checks a state.
Result<State, Error> restore(const Snapshot& snap);

// Whether s could arise in a game: 52 distinct cards, stock face down, waste and foundations
// face up, foundations by suit from the ace, at most i face-down cards in column i, all of them
// beneath the face-up ones, which form a descending run of alternating colours.
Result<void, Error> validate(const State& s);

// A game in play: the state and every earlier state for undo.
struct Game {
  State state;
  std::vector<Snapshot> history;  // oldest first
};
Game new_game(std::uint64_t seed, DrawCount draw = DrawCount::one);
// Plays a legal move (recording the state before it) or returns the refusal, changing nothing.
std::optional<Refusal> play(Game& g, const Move& m);
// Steps back one move; false when there is nothing to undo.
bool undo(Game& g);

}  // namespace construe::solitaire
