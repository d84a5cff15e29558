// Building Klondike layouts in tests from short card names.
#pragma once

#include <catch2/catch.hpp>
#include <initializer_list>
#include <string>

#include "construe/solitaire/klondike.hpp"

namespace solitaire_test {

using namespace construe::solitaire;

inline Card card(const std::string& name) {
  const std::optional<Card> c = parse_card(name);
  REQUIRE(c.has_value());
  return *c;
}
inline PlacedCard up(const std::string& name) {
  return {card(name), true};
}
inline PlacedCard down(const std::string& name) {
  return {card(name), false};
}
inline PileRef col(int c) {
  return column_pile(*ColumnIndex::make(c));
}
inline PileRef found(Suit s) {
  return foundation_pile(s);
}

}  // namespace solitaire_test
