// Writing and reading the JSON form of a state. Reading checks shape and types first, with
// the place of each fault in its message, then validate() checks the layout as a game.
#include "construe/solitaire/state_json.hpp"

#include <set>

namespace construe::solitaire {

namespace {

using nlohmann::json;

constexpr std::string_view kSuitLetters = "CDHS";

json names(const Pile& p) {
  json out = json::array();
  for (const PlacedCard& pc : p)
    out.push_back(short_name(pc.card));
  return out;
}

// A reader that stops at the first fault and remembers where it was.
struct Reader {
  std::string fault;

  bool bad(const std::string& where, const std::string& what) {
    if (fault.empty()) fault = where + ": " + what;
    return false;
  }

  bool keys(const json& j, const std::string& where, const std::set<std::string>& allowed) {
    if (!j.is_object()) return bad(where, "must be an object");
    for (const auto& [key, v] : j.items()) {
      if (!allowed.count(key)) return bad(where, "unknown key \"" + key + "\"");
    }
    for (const std::string& key : allowed) {
      if (!j.contains(key)) return bad(where, "lacks \"" + key + "\"");
    }
    return true;
  }

  std::optional<Card> card(const json& j, const std::string& where) {
    if (!j.is_string()) {
      bad(where, "a card must be a string such as \"5H\"");
      return std::nullopt;
    }
    std::optional<Card> c = parse_card(j.get_ref<const std::string&>());
    if (!c) bad(where, "\"" + j.get<std::string>() + "\" names no card");
    return c;
  }

  // A pile of card names that all lie face_up (or all face down).
  bool names_pile(const json& j, const std::string& where, bool face_up, Pile& out) {
    if (!j.is_array()) return bad(where, "must be an array of card names");
    if (j.size() > static_cast<std::size_t>(kDeckSize)) return bad(where, "holds over 52 cards");
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::optional<Card> c = card(j[i], where + "[" + std::to_string(i) + "]");
      if (!c) return false;
      out.push_back({*c, face_up});
    }
    return true;
  }

  bool column(const json& j, const std::string& where, Pile& out) {
    if (!j.is_array()) return bad(where, "must be an array of {\"card\", \"up\"} objects");
    if (j.size() > static_cast<std::size_t>(kDeckSize)) return bad(where, "holds over 52 cards");
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string at = where + "[" + std::to_string(i) + "]";
      if (!keys(j[i], at, {"card", "up"})) return false;
      const std::optional<Card> c = card(j[i]["card"], at + ".card");
      if (!c) return false;
      if (!j[i]["up"].is_boolean()) return bad(at + ".up", "must be true or false");
      out.push_back({*c, j[i]["up"].get<bool>()});
    }
    return true;
  }

  bool header(const json& j, State& s) {
    if (j["format"] != kStateFormat) {
      return bad("format", "must be \"" + std::string(kStateFormat) + "\"");
    }
    if (j["version"] != kStateVersion) {
      return bad("version", "must be " + std::to_string(kStateVersion));
    }
    if (j["draw"] == 1) {
      s.draw = DrawCount::one;
    } else if (j["draw"] == 3) {
      s.draw = DrawCount::three;
    } else {
      return bad("draw", "must be 1 or 3");
    }
    return true;
  }

  bool foundations(const json& j, State& s) {
    if (!keys(j, "foundations", {"C", "D", "H", "S"})) return false;
    for (std::size_t f = 0; f < 4; ++f) {
      const std::string suit(1, kSuitLetters[f]);
      if (!names_pile(j[suit], "foundations." + suit, true, s.foundations[f])) return false;
    }
    return true;
  }

  bool tableau(const json& j, State& s) {
    if (!j.is_array() || j.size() != static_cast<std::size_t>(kColumns)) {
      return bad("tableau", "must be an array of 7 columns");
    }
    for (std::size_t c = 0; c < s.tableau.size(); ++c) {
      if (!column(j[c], "tableau[" + std::to_string(c) + "]", s.tableau[c])) return false;
    }
    return true;
  }

  bool state(const json& j, State& s) {
    return keys(j, "state",
                {"format", "version", "draw", "stock", "waste", "foundations", "tableau"}) &&
           header(j, s) && names_pile(j["stock"], "stock", false, s.stock) &&
           names_pile(j["waste"], "waste", true, s.waste) && foundations(j["foundations"], s) &&
           tableau(j["tableau"], s);
  }
};

}  // namespace

nlohmann::json state_to_json(const State& s) {
  json tableau = json::array();
  for (const Pile& column : s.tableau) {
    json cards = json::array();
    for (const PlacedCard& pc : column) {
      cards.push_back({{"card", short_name(pc.card)}, {"up", pc.face_up}});
    }
    tableau.push_back(std::move(cards));
  }
  json foundations = json::object();
  for (std::size_t f = 0; f < 4; ++f) {
    foundations[std::string(1, kSuitLetters[f])] = names(s.foundations[f]);
  }
  return {{"format", kStateFormat},           {"version", kStateVersion},
          {"draw", static_cast<int>(s.draw)}, {"stock", names(s.stock)},
          {"waste", names(s.waste)},          {"foundations", std::move(foundations)},
          {"tableau", std::move(tableau)}};
}

Result<State, Error> state_from_json(const nlohmann::json& j) {
  Reader reader;
  State s;
  if (!reader.state(j, s)) return failure(Error{"state file: " + reader.fault});
  if (auto valid = validate(s); !valid) {
    return failure(Error{"state file: " + valid.error().message});
  }
  return s;
}

Result<State, Error> parse_state(std::string_view text) {
  if (text.size() > kMaxStateBytes) {
    return failure(Error{"state file: larger than " + std::to_string(kMaxStateBytes) + " bytes"});
  }
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return failure(Error{"state file: not valid JSON"});
  return state_from_json(j);
}

nlohmann::json move_to_json(const Move& m) {
  switch (m.kind) {
    case MoveKind::draw:
      return {{"move", "draw"}};
    case MoveKind::turn_over:
      return {{"move", "turn_over"}, {"column", m.from.index + 1}};
    case MoveKind::move_cards:
      break;
  }
  return {{"move", "cards"},
          {"from", pile_id(m.from)},
          {"to", pile_id(m.to)},
          {"count", static_cast<int>(m.count)}};
}

Result<Move, Error> move_from_json(const nlohmann::json& j) {
  Reader reader;
  const auto refuse = [&]() { return failure(Error{"move: " + reader.fault}); };
  if (!j.is_object() || !j.contains("move")) {
    reader.bad("move", "must be an object with a \"move\" key");
    return refuse();
  }
  const json& kind = j["move"];
  if (kind == "draw") {
    if (!reader.keys(j, "draw", {"move"})) return refuse();
    return draw_move();
  }
  if (kind == "turn_over") {
    if (!reader.keys(j, "turn_over", {"move", "column"})) return refuse();
    const json& column = j["column"];
    const std::optional<ColumnIndex> c =
        column.is_number_integer() ? ColumnIndex::make(column.get<int>() - 1) : std::nullopt;
    if (!c) {
      reader.bad("column", "must be a column number 1..7");
      return refuse();
    }
    return turn_over_move(*c);
  }
  if (kind != "cards") {
    reader.bad("move", "must be \"draw\", \"turn_over\" or \"cards\"");
    return refuse();
  }
  if (!reader.keys(j, "cards", {"move", "from", "to", "count"})) return refuse();
  const auto pile_at = [&](const char* key) -> std::optional<PileRef> {
    const json& id = j[key];
    std::optional<PileRef> p;
    if (id.is_string()) p = parse_pile_id(id.get_ref<const std::string&>());
    if (!p) reader.bad(key, "must name a pile such as \"column:3\"");
    return p;
  };
  const std::optional<PileRef> from = pile_at("from");
  const std::optional<PileRef> to = from ? pile_at("to") : std::nullopt;
  if (!from || !to) return refuse();
  const json& count = j["count"];
  if (!count.is_number_integer() || count.get<long long>() < 1 ||
      count.get<long long>() > kDeckSize) {
    reader.bad("count", "must be a number of cards 1..52");
    return refuse();
  }
  return cards_move(*from, *to, count.get<int>());
}

}  // namespace construe::solitaire
