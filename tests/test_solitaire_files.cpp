// The state file (JSON) round-trips and refuses layouts that no game reaches; the text and SVG
// pictures show every pile.
#include <algorithm>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <map>
#include <sstream>

#include "construe/solitaire/picture.hpp"
#include "construe/solitaire/state_json.hpp"
#include "test_solitaire_support.hpp"

using namespace solitaire_test;
using nlohmann::json;

namespace {

// A game some way in: cards on foundations, in the waste, turned over in columns.
State played(std::uint64_t seed, int steps) {
  Game g = new_game(seed);
  for (int step = 0; step < steps; ++step) {
    const std::vector<Move> moves = legal_moves(g.state);
    if (moves.empty()) break;
    // Prefer what changes the layout most: the last legal move lists card moves.
    REQUIRE_FALSE(play(g, moves.back()));
  }
  return g.state;
}

std::string refusal_of(const json& j) {
  const Result<State, construe::Error> r = state_from_json(j);
  REQUIRE_FALSE(r);
  return r.error().message;
}

}  // namespace

TEST_CASE("solitaire state file: the JSON form reads back as the same state", "[solitaire]") {
  for (int steps : {0, 10, 40}) {
    const State s = played(21, steps);
    const json j = state_to_json(s);
    CHECK(state_from_json(j).value() == s);
    CHECK(parse_state(j.dump()).value() == s);
  }
  State three = deal(4, DrawCount::three);
  CHECK(parse_state(state_to_json(three).dump()).value() == three);
}

TEST_CASE("solitaire state file: hostile files are refused with the place of the fault",
          "[solitaire]") {
  const json good = state_to_json(deal(8));
  REQUIRE(state_from_json(good));

  json dup = good;
  dup["stock"][0] = dup["stock"][1];
  CHECK(refusal_of(dup).find("appears twice") != std::string::npos);

  json missing = good;
  missing["stock"].erase(missing["stock"].size() - 1);
  CHECK(refusal_of(missing) == "state file: the layout holds 51 cards, not 52");

  json extra = good;
  extra["tableau"][0].push_back({{"card", "AS"}, {"up", true}});
  CHECK(refusal_of(extra).find("appears twice") != std::string::npos);

  json name = good;
  name["waste"] = {"1H"};
  CHECK(refusal_of(name) == "state file: waste[0]: \"1H\" names no card");

  json type = good;
  type["tableau"][2][1]["up"] = "yes";
  CHECK(refusal_of(type) == "state file: tableau[2][1].up: must be true or false");

  json down_on_up = good;  // column 3: face-down, face-down, face-up -> put the face-up one low
  std::swap(down_on_up["tableau"][2][0]["up"], down_on_up["tableau"][2][2]["up"]);
  CHECK(refusal_of(down_on_up) == "state file: column 3 has a face-down card above a face-up one");

  json too_many_down = good;  // column 1 holds at most 0 face-down cards
  too_many_down["tableau"][0][0]["up"] = false;
  CHECK(refusal_of(too_many_down).find("column 1 has 1 face-down cards") != std::string::npos);

  State no_ace = deal(8);  // a two of hearts on its foundation with no ace beneath
  const Location two = locate(no_ace, card("2H")).value();
  Pile& from = pile(no_ace, two.pile);
  from.erase(from.begin() + static_cast<std::ptrdiff_t>(two.position));
  no_ace.foundations[index(Suit::hearts)] = {up("2H")};
  CHECK(refusal_of(state_to_json(no_ace)).find("foundation of H must hold AH") !=
        std::string::npos);

  State wrong_suit = deal(8);  // an ace of clubs on the spades foundation
  const Location ace = locate(wrong_suit, card("AC")).value();
  Pile& ace_pile = pile(wrong_suit, ace.pile);
  ace_pile.erase(ace_pile.begin() + static_cast<std::ptrdiff_t>(ace.position));
  wrong_suit.foundations[index(Suit::spades)] = {up("AC")};
  json wrong_suit_json = state_to_json(wrong_suit);
  CHECK(refusal_of(wrong_suit_json).find("foundation of S must hold AS") != std::string::npos);

  State crowded = deal(8);  // a column card in the waste: 25 cards in stock and waste
  crowded.waste.push_back(crowded.tableau[6].back());
  crowded.tableau[6].pop_back();
  CHECK(refusal_of(state_to_json(crowded)) ==
        "state file: stock and waste hold more than the 24 cards the deal leaves");

  json unknown = good;
  unknown["jokers"] = 2;
  CHECK(refusal_of(unknown) == "state file: state: unknown key \"jokers\"");

  json lacks = good;
  lacks.erase("waste");
  CHECK(refusal_of(lacks) == "state file: state: lacks \"waste\"");

  json draw = good;
  draw["draw"] = 2;
  CHECK(refusal_of(draw) == "state file: draw: must be 1 or 3");

  json columns = good;
  columns["tableau"].erase(6);
  CHECK(refusal_of(columns) == "state file: tableau: must be an array of 7 columns");

  json format = good;
  format["format"] = "something-else";
  CHECK(refusal_of(format) == "state file: format: must be \"construe-klondike-state\"");

  CHECK(refusal_of(json::array()) == "state file: state: must be an object");
  const std::string deep = std::string(30000, '[') + std::string(30000, ']');
  CHECK(parse_state(deep).error().message == "state file: state: must be an object");
  CHECK(parse_state("{\"format\": \"\xff\xfe\"}").error().message == "state file: not valid JSON");
  CHECK(parse_state("{\"format\": ").error().message == "state file: not valid JSON");
  CHECK(parse_state(std::string(kMaxStateBytes + 1, ' ')).error().message.find("larger than") !=
        std::string::npos);
}

TEST_CASE("solitaire state file: a column must hold a descending alternating run face up",
          "[solitaire]") {
  State s = deal(8);
  const Card top = s.tableau[0].back().card;
  // A stock card of the same colour as column 1's top, laid face up on it.
  const auto same_colour = std::find_if(s.stock.begin(), s.stock.end(), [&](const PlacedCard& pc) {
    return colour(pc.card) == colour(top);
  });
  REQUIRE(same_colour != s.stock.end());
  s.tableau[0].push_back({same_colour->card, true});
  s.stock.erase(same_colour);
  CHECK(refusal_of(state_to_json(s)) ==
        "state file: column 1: " + short_name(s.tableau[0].back().card) + " cannot lie on " +
            short_name(top));
}

TEST_CASE("solitaire text picture: stock, waste, foundations and the columns, ASCII only",
          "[solitaire]") {
  State s;
  s.stock = {down("2C"), down("3C")};
  s.waste = {up("4C"), up("5C"), up("6C"), up("7C")};
  s.foundations[index(Suit::hearts)] = {up("AH"), up("2H")};
  s.tableau[0] = {up("KS")};
  s.tableau[2] = {down("9D"), up("10H"), up("9S")};
  CHECK(text_picture(s) ==
        "## 2  5C 6C 7C    C:-- D:-- H:2H S:--\n"
        "1   2   3   4   5   6   7\n"
        "KS      ##\n"
        "        10H\n"
        "        9S\n");
  State empty;
  CHECK(text_picture(empty).substr(0, 6) == "--  --");
}

TEST_CASE("solitaire SVG picture: well-formed, each visible card once where it lies",
          "[solitaire]") {
  namespace pt = boost::property_tree;
  const State s = played(21, 40);
  std::istringstream in(svg_picture(s));
  pt::ptree tree;
  REQUIRE_NOTHROW(pt::read_xml(in, tree));
  const pt::ptree& svg = tree.get_child("svg");
  CHECK(svg.get<std::string>("<xmlattr>.xmlns") == "http://www.w3.org/2000/svg");

  std::map<std::string, int> faces;
  int backs = 0;
  for (const auto& [tag, child] : svg) {
    if (tag != "g" || child.get<std::string>("<xmlattr>.class", "") == "slot") continue;
    const std::string name = child.get<std::string>("<xmlattr>.data-card");
    if (name == "##") {
      ++backs;
    } else {
      ++faces[name];
      CHECK(child.get<std::string>("text") == name);
    }
  }
  // Shown: every column card, the stock's top (face down), up to three waste cards and each
  // foundation's top.
  int want_faces = 0, want_backs = s.stock.empty() ? 0 : 1;
  for (const Pile& p : s.tableau) {
    for (const PlacedCard& pc : p)
      (pc.face_up ? want_faces : want_backs) += 1;
  }
  want_faces += static_cast<int>(std::min<std::size_t>(3, s.waste.size()));
  for (const Pile& f : s.foundations)
    want_faces += f.empty() ? 0 : 1;
  CHECK(backs == want_backs);
  int total_faces = 0;
  for (const auto& [name, n] : faces) {
    CHECK(n == 1);
    total_faces += n;
  }
  CHECK(total_faces == want_faces);
}

TEST_CASE("solitaire moves as data: pile ids and the JSON form of a move round-trip",
          "[solitaire]") {
  std::vector<PileRef> piles = {stock_pile(), waste_pile()};
  for (Suit s : kSuits)
    piles.push_back(foundation_pile(s));
  for (int c = 0; c < kColumns; ++c)
    piles.push_back(col(c));
  for (PileRef p : piles)
    CHECK(parse_pile_id(pile_id(p)) == p);
  CHECK(pile_id(col(2)) == "column:3");
  CHECK(pile_id(found(Suit::hearts)) == "foundation:H");
  for (const char* bad : {"", "column:0", "column:8", "column:12", "foundation:X", "Stock"}) {
    CHECK_FALSE(parse_pile_id(bad).has_value());
  }

  for (const Move& m : legal_moves(played(21, 30))) {
    CHECK(move_from_json(move_to_json(m)).value() == m);
  }
  CHECK(move_to_json(cards_move(col(1), found(Suit::spades))) ==
        json::parse(R"({"move": "cards", "from": "column:2", "to": "foundation:S", "count": 1})"));
  CHECK(move_to_json(turn_over_move(ColumnIndex{6})) ==
        json::parse(R"({"move": "turn_over", "column": 7})"));

  const auto refused = [](const char* text) {
    const Result<Move, construe::Error> m = move_from_json(json::parse(text));
    REQUIRE_FALSE(m);
    return m.error().message;
  };
  CHECK(refused(R"([1])") == "move: move: must be an object with a \"move\" key");
  CHECK(refused(R"({"move": "shuffle"})") ==
        "move: move: must be \"draw\", \"turn_over\" or \"cards\"");
  CHECK(refused(R"({"move": "draw", "count": 3})") == "move: draw: unknown key \"count\"");
  CHECK(refused(R"({"move": "turn_over", "column": 0})") ==
        "move: column: must be a column number 1..7");
  CHECK(refused(R"({"move": "cards", "from": "column:9", "to": "waste", "count": 1})") ==
        "move: from: must name a pile such as \"column:3\"");
  CHECK(refused(R"({"move": "cards", "from": "waste", "to": 4, "count": 1})") ==
        "move: to: must name a pile such as \"column:3\"");
  CHECK(refused(R"({"move": "cards", "from": "waste", "to": "column:1", "count": 1e9})") ==
        "move: count: must be a number of cards 1..52");
  CHECK(refused(R"({"move": "cards", "from": "waste", "to": "column:1"})") ==
        "move: cards: lacks \"count\"");
}
