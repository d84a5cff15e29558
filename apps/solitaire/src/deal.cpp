// The deal: a Fisher-Yates shuffle over std::mt19937_64 with a bounded draw of our own, so
// that a seed gives the same layout with every standard library (std::shuffle and the std
// distributions are implementation-defined).
#include <limits>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

std::uint64_t bounded_draw(std::mt19937_64& gen, std::uint64_t bound) {
  // Accept only raw values below the largest multiple of bound, so that every remainder is
  // equally likely.
  if (bound == 0) return 0;
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = kMax - kMax % bound;
  std::uint64_t raw = gen();
  while (raw >= limit)
    raw = gen();
  return raw % bound;
}

std::array<Card, kDeckSize> shuffled_deck(std::uint64_t seed) {
  std::array<Card, kDeckSize> deck{};
  for (int i = 0; i < kDeckSize; ++i)
    deck[static_cast<std::size_t>(i)] = card_of_ordinal(i);
  std::mt19937_64 gen(seed);
  for (std::size_t i = deck.size() - 1; i > 0; --i) {
    const auto j = static_cast<std::size_t>(bounded_draw(gen, i + 1));
    std::swap(deck[i], deck[j]);
  }
  return deck;
}

State deal(std::uint64_t seed, DrawCount draw) {
  const std::array<Card, kDeckSize> deck = shuffled_deck(seed);
  State s;
  s.draw = draw;
  std::size_t next = 0;
  for (int row = 0; row < kColumns; ++row) {
    for (int col = row; col < kColumns; ++col) {
      s.tableau[static_cast<std::size_t>(col)].push_back({deck[next++], col == row});
    }
  }
  while (next < deck.size())
    s.stock.push_back({deck[next++], false});
  return s;
}

}  // namespace construe::solitaire
