// The Klondike rules: every legal kind of move and every refusal reason, on small layouts
// built for the rule at hand (the rules need no full deck).
#include <algorithm>
#include <set>

#include "test_solitaire_support.hpp"

using namespace solitaire_test;

namespace {

std::optional<Refusal> refusal(const State& s, const Move& m) {
  return check(s, m);
}

}  // namespace

TEST_CASE("solitaire cards: short names round-trip, colours and ordinals", "[solitaire]") {
  for (int o = 0; o < kDeckSize; ++o) {
    const Card c = card_of_ordinal(o);
    CHECK(ordinal(c) == o);
    CHECK(parse_card(short_name(c)) == c);
  }
  CHECK(short_name(Card{Suit::hearts, Rank::ten}) == "10H");
  CHECK(short_name(Card{Suit::spades, Rank::queen}) == "QS");
  CHECK(colour(card("5H")) == Colour::red);
  CHECK(colour(card("5D")) == Colour::red);
  CHECK(colour(card("5C")) == Colour::black);
  CHECK(colour(card("5S")) == Colour::black);
  for (const char* bad : {"", "H", "1H", "11H", "5X", "5h", "AHH", "010H"}) {
    CHECK_FALSE(parse_card(bad).has_value());
  }
  CHECK(short_name(Card{Suit::clubs, static_cast<Rank>(0)}) == "??");
  CHECK_FALSE(ColumnIndex::make(-1).has_value());
  CHECK_FALSE(ColumnIndex::make(7).has_value());
  CHECK(ColumnIndex::make(6)->value == 6);
}

TEST_CASE("solitaire tableau to tableau: a face-up run onto the other colour one rank higher",
          "[solitaire]") {
  State s;
  s.tableau[0] = {down("KC"), up("6S")};
  s.tableau[1] = {down("2C"), up("5H")};
  s.tableau[2] = {up("9D"), up("8C"), up("7H")};
  s.tableau[3] = {up("8S")};
  s.tableau[4] = {up("6C")};
  s.tableau[5] = {up("8H")};

  const Move red_five = cards_move(col(1), col(0));
  REQUIRE_FALSE(refusal(s, red_five));
  const State after = apply(s, red_five).value();
  CHECK(after.tableau[0] == Pile{down("KC"), up("6S"), up("5H")});
  CHECK(after.tableau[1] == Pile{down("2C")});

  CHECK_FALSE(refusal(s, cards_move(col(2), col(3), 1)));                               // 7H on 8S
  CHECK(refusal(s, cards_move(col(2), col(5), 1)) == Refusal::not_alternating_colour);  // 7H, 8H
  CHECK_FALSE(refusal(s, cards_move(col(1), col(4))));                         // 5H on 6C as well
  CHECK(refusal(s, cards_move(col(0), col(5))) == Refusal::not_one_lower);     // 6S on 8H
  CHECK(refusal(s, cards_move(col(2), col(5), 2)) == Refusal::not_one_lower);  // 8C on 8H
  CHECK(refusal(s, cards_move(col(3), col(4))) == Refusal::not_alternating_colour);  // 8S, 6C
  CHECK(refusal(s, cards_move(col(1), col(1))) == Refusal::same_pile);
  // A run moves as a whole: 9C and 8H together onto 10H.
  State runs;
  runs.tableau[0] = {up("10D"), up("9C"), up("8H")};
  runs.tableau[1] = {up("10H")};
  const Move run = cards_move(col(0), col(1), 2);
  REQUIRE_FALSE(refusal(runs, run));
  CHECK(apply(runs, run).value().tableau[1] == Pile{up("10H"), up("9C"), up("8H")});
  CHECK(apply(runs, run).value().tableau[0] == Pile{up("10D")});
}

TEST_CASE("solitaire runs: only face-up cards in alternating descending order move together",
          "[solitaire]") {
  State s;
  s.tableau[0] = {down("QD"), up("9C"), up("8H")};
  s.tableau[1] = {up("10H")};
  s.tableau[2] = {up("7C"), up("6C")};  // not a run (same colour), as a hostile layout has it
  s.tableau[3] = {up("8D")};
  s.tableau[4] = {up("9H"), up("7S")};  // not one lower inside
  CHECK(refusal(s, cards_move(col(0), col(1), 3)) == Refusal::card_face_down);
  CHECK(refusal(s, cards_move(col(0), col(1), 4)) == Refusal::no_such_cards);
  CHECK(refusal(s, cards_move(col(0), col(1), 0)) == Refusal::no_such_cards);
  CHECK(refusal(s, cards_move(col(0), col(1), 257)) == Refusal::no_such_cards);
  CHECK(refusal(s, cards_move(col(0), col(1), -1)) == Refusal::no_such_cards);
  CHECK(refusal(s, cards_move(col(2), col(3), 2)) == Refusal::not_alternating_colour);
  CHECK(refusal(s, cards_move(col(4), col(1), 2)) == Refusal::not_one_lower);
  CHECK(refusal(s, cards_move(col(5), col(1))) == Refusal::empty_pile);
}

TEST_CASE("solitaire empty columns take a king or a run starting with a king", "[solitaire]") {
  State s;
  s.tableau[0] = {down("2C"), up("KH"), up("QS")};
  s.tableau[1] = {up("QD")};
  s.waste = {up("KS")};
  REQUIRE(s.tableau[2].empty());
  CHECK_FALSE(refusal(s, cards_move(col(0), col(2), 2)));
  CHECK_FALSE(refusal(s, cards_move(waste_pile(), col(2))));
  CHECK(refusal(s, cards_move(col(0), col(2), 1)) == Refusal::only_king_on_empty);
  CHECK(refusal(s, cards_move(col(1), col(2))) == Refusal::only_king_on_empty);
  const State after = apply(s, cards_move(col(0), col(2), 2)).value();
  CHECK(after.tableau[2] == Pile{up("KH"), up("QS")});
  CHECK(after.tableau[0] == Pile{down("2C")});
}

TEST_CASE("solitaire foundations: the own suit upwards from the ace, one card at a time",
          "[solitaire]") {
  State s;
  s.foundations[index(Suit::hearts)] = {up("AH"), up("2H")};
  s.tableau[0] = {up("3H")};
  s.tableau[1] = {up("4H")};
  s.tableau[2] = {up("AS")};
  s.tableau[3] = {up("4C"), up("3H")};
  s.tableau[4] = {up("2S")};
  s.waste = {up("5D"), up("AD")};

  CHECK_FALSE(refusal(s, cards_move(col(0), found(Suit::hearts))));
  CHECK_FALSE(refusal(s, cards_move(col(2), found(Suit::spades))));
  CHECK_FALSE(refusal(s, cards_move(waste_pile(), found(Suit::diamonds))));
  CHECK(refusal(s, cards_move(col(1), found(Suit::hearts))) == Refusal::not_next_rank);
  CHECK(refusal(s, cards_move(col(4), found(Suit::spades))) == Refusal::not_next_rank);
  CHECK(refusal(s, cards_move(col(2), found(Suit::hearts))) == Refusal::wrong_suit);
  CHECK(refusal(s, cards_move(col(2), found(Suit::clubs))) == Refusal::wrong_suit);
  CHECK(refusal(s, cards_move(col(3), found(Suit::hearts), 2)) == Refusal::not_on_top);

  const State after = apply(s, cards_move(col(0), found(Suit::hearts))).value();
  CHECK(after.foundations[index(Suit::hearts)] == Pile{up("AH"), up("2H"), up("3H")});
  CHECK(after.tableau[0].empty());
}

TEST_CASE("solitaire from a foundation back to a column", "[solitaire]") {
  State s;
  s.foundations[index(Suit::hearts)] = {up("AH"), up("2H"), up("3H")};
  s.tableau[0] = {up("4S")};
  s.tableau[1] = {up("4D")};
  CHECK_FALSE(refusal(s, cards_move(found(Suit::hearts), col(0))));
  CHECK(refusal(s, cards_move(found(Suit::hearts), col(1))) == Refusal::not_alternating_colour);
  CHECK(refusal(s, cards_move(found(Suit::hearts), col(0), 2)) == Refusal::not_on_top);
  CHECK(refusal(s, cards_move(found(Suit::clubs), col(0))) == Refusal::empty_pile);
  CHECK(refusal(s, cards_move(found(Suit::hearts), found(Suit::clubs))) == Refusal::wrong_suit);
  const State after = apply(s, cards_move(found(Suit::hearts), col(0))).value();
  CHECK(after.tableau[0] == Pile{up("4S"), up("3H")});
  CHECK(after.foundations[index(Suit::hearts)].size() == 2);
}

TEST_CASE("solitaire waste: its top card goes to a column or a foundation", "[solitaire]") {
  State s;
  s.waste = {up("9C"), up("7D")};
  s.tableau[0] = {up("8S")};
  CHECK_FALSE(refusal(s, cards_move(waste_pile(), col(0))));
  CHECK(refusal(s, cards_move(waste_pile(), col(0), 2)) == Refusal::not_on_top);
  CHECK(refusal(s, cards_move(col(0), waste_pile())) == Refusal::not_a_target);
  CHECK(refusal(s, cards_move(col(0), stock_pile())) == Refusal::not_a_target);
  CHECK(apply(s, cards_move(waste_pile(), col(0))).value().waste == Pile{up("9C")});
  // Nothing moves straight from the stock: its cards lie face down.
  s.stock = {down("AC")};
  CHECK(refusal(s, cards_move(stock_pile(), found(Suit::clubs))) == Refusal::card_face_down);
}

TEST_CASE("solitaire a face-down card is turned over by a move of its own", "[solitaire]") {
  State s;
  s.tableau[0] = {down("5C"), down("9H")};
  s.tableau[1] = {up("10S")};
  const ColumnIndex first{0};
  CHECK(refusal(s, cards_move(col(0), col(1))) == Refusal::card_face_down);
  CHECK(refusal(s, turn_over_move(ColumnIndex{1})) == Refusal::already_face_up);
  CHECK(refusal(s, turn_over_move(ColumnIndex{2})) == Refusal::empty_pile);
  // Nothing goes onto a face-down card either.
  s.waste = {up("8C")};
  CHECK(refusal(s, cards_move(waste_pile(), col(0))) == Refusal::card_face_down);
  const State after = apply(s, turn_over_move(first)).value();
  CHECK(after.tableau[0] == Pile{down("5C"), up("9H")});
  CHECK_FALSE(refusal(after, cards_move(col(0), col(1))));
}

TEST_CASE("solitaire draw one and draw three; an empty stock takes the waste back", "[solitaire]") {
  State s;
  s.stock = {down("2C"), down("3C"), down("4C"), down("5C")};  // 5C on top
  State one = apply(s, draw_move()).value();
  CHECK(one.waste == Pile{up("5C")});
  CHECK(one.stock.size() == 3);

  s.draw = DrawCount::three;
  State three = apply(s, draw_move()).value();
  CHECK(three.waste == Pile{up("5C"), up("4C"), up("3C")});
  CHECK(three.stock == Pile{down("2C")});
  three = apply(three, draw_move()).value();  // fewer than three left: draws what there is
  CHECK(three.waste.size() == 4);
  CHECK(three.stock.empty());
  const State recycled = apply(three, draw_move()).value();
  CHECK(recycled.waste.empty());
  CHECK(recycled.stock == s.stock);  // the same order as before the first draw

  CHECK(refusal(State{}, draw_move()) == Refusal::empty_pile);
}

TEST_CASE("solitaire a move of a card takes the cards above it along", "[solitaire]") {
  State s;
  s.tableau[0] = {down("KD"), up("9C"), up("8H")};
  s.tableau[1] = {up("10H")};
  s.waste = {up("QC"), up("JD")};
  s.stock = {down("AC")};
  const Move m = move_of_card(s, card("9C"), col(1)).value();
  CHECK(m == cards_move(col(0), col(1), 2));
  CHECK(move_of_card(s, card("KD"), col(1)).error() == Refusal::card_face_down);
  CHECK(move_of_card(s, card("AC"), found(Suit::clubs)).error() == Refusal::card_face_down);
  CHECK(move_of_card(s, card("QC"), col(1)).error() == Refusal::not_on_top);
  CHECK(move_of_card(s, card("2S"), col(1)).error() == Refusal::no_such_cards);
}

TEST_CASE("solitaire every refusal has a distinct name", "[solitaire]") {
  std::set<std::string_view> names;
  for (int r = 0; r < kRefusals; ++r)
    names.insert(refusal_name(static_cast<Refusal>(r)));
  CHECK(names.size() == static_cast<std::size_t>(kRefusals));
  CHECK(refusal_name(Refusal::only_king_on_empty) == "only_king_on_empty");
}

TEST_CASE("solitaire queries: where a card is, what is on top, what is free, the legal moves",
          "[solitaire]") {
  State s;
  s.tableau[0] = {down("KD"), up("AH")};
  s.tableau[1] = {up("3S")};
  s.tableau[2] = {down("4D")};
  s.waste = {up("2S"), up("2H")};
  s.foundations[index(Suit::spades)] = {up("AS")};

  CHECK(locate(s, card("KD")) == Location{col(0), 0, false});
  CHECK(locate(s, card("2S")) == Location{waste_pile(), 0, true});
  CHECK(locate(s, card("AS")) == Location{found(Suit::spades), 0, true});
  CHECK_FALSE(locate(s, card("QS")).has_value());
  CHECK(column_with_top(s, card("AH")) == ColumnIndex{0});
  CHECK(column_with_top(s, card("4D")) == ColumnIndex{2});
  CHECK_FALSE(column_with_top(s, card("KD")).has_value());
  CHECK_FALSE(column_with_top(s, card("2H")).has_value());
  CHECK(is_free(s, card("AH")));
  CHECK_FALSE(is_free(s, card("2S")));  // under 2H in the waste
  CHECK_FALSE(is_free(s, card("3S")));  // 2S is not on the foundation yet
  CHECK_FALSE(is_free(s, card("2H")));  // AH is not on the foundation yet

  const std::vector<Move> moves = legal_moves(s);
  const std::vector<Move> expected = {
      draw_move(),  // the stock is empty: the waste goes back
      turn_over_move(ColumnIndex{2}), cards_move(waste_pile(), col(1)),  // 2H on 3S
      cards_move(col(0), found(Suit::hearts)),                           // AH home
  };
  CHECK(moves == expected);
  CHECK(movable_cards(s) == std::vector<Card>{card("2H"), card("AH")});
  CHECK_FALSE(is_won(s));
}

TEST_CASE("solitaire a layout with every card home is won", "[solitaire]") {
  State s;
  for (Suit suit : kSuits) {
    for (int r = 1; r <= kRanks; ++r) {
      s.foundations[index(suit)].push_back({Card{suit, static_cast<Rank>(r)}, true});
    }
  }
  CHECK(is_won(s));
  // A king may still come down to an empty column: winning ends nothing by itself.
  CHECK(legal_moves(s).size() == 4 * 7);
  s.foundations[0].pop_back();
  CHECK_FALSE(is_won(s));
}
