// The solitaire application with typed requests (no grammar): moves and every family of
// refusal, draw, undo, turn over, where/which/yes-no questions, a clarification and its
// answers, a pronoun through the reference query, and the replies in the words of the
// task's English and Spanish reply files.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "construe/reply/reply.hpp"
#include "construe/request/request.hpp"
#include "construe/solitaire/application.hpp"
#include "construe/solitaire/state_json.hpp"
#include "support/tables.hpp"

using namespace construe;
using nlohmann::json;
namespace fs = std::filesystem;
using solitaire::SolitaireApplication;

namespace {

// The solitaire ontology's things (grammars/solitaire/solitaire.ont) as a type oracle.
bool isa(std::string_view sub, std::string_view super) {
  static const std::map<std::string, std::string, std::less<>> parent{
      {"card", "object"}, {"pile", "object"}, {"column", "pile"},  {"foundation", "pile"},
      {"stock", "pile"},  {"waste", "pile"},  {"object", "entity"}};
  for (std::string type(sub);;) {
    if (type == super) return true;
    const auto it = parent.find(type);
    if (it == parent.end()) return false;
    type = it->second;
  }
}

// The deal of seed 2026 (tests/data/solitaire/deal_seed_2026.txt): column tops 5D, 6H,
// KD, 7C, AS, 2D, 9D, one face-down card under 6H.
SolitaireApplication game_2026() {
  return SolitaireApplication(solitaire::new_game(2026));
}

json card(std::map<std::string, std::string> features, std::string givenness = "definite",
          std::string color = "") {
  json d{{"type", "card"}, {"givenness", givenness}, {"number", "singular"}};
  if (!features.empty()) d["features"] = features;
  if (!color.empty()) d["color"] = color;
  return d;
}
json named(const std::string& name, const std::string& type = "card") {
  return {{"type", type}, {"referent", name}, {"givenness", "definite"}, {"number", "singular"}};
}
json column(int n) {
  return {{"type", "column"},
          {"givenness", "definite"},
          {"number", "singular"},
          {"features", {{"position", std::to_string(n)}}}};
}

app::Outcome run(SolitaireApplication& app, const json& ntuple) {
  auto r = request::from_json(ntuple);
  INFO(ntuple.dump());
  if (!r) FAIL(r.error().pointer + ": " + r.error().message);
  return app.carry_out(r.value(), isa);
}

json move_card(json what, json goal = nullptr, const std::string& relation = "on") {
  json process{{"kind", "caused_motion"}, {"action", "move"}, {"acted_upon", std::move(what)}};
  if (!goal.is_null()) process["goal"] = {{"relation", relation}, {"object", std::move(goal)}};
  return {{"predicate_type", "command"}, {"return_type", "error_descriptor"}, {"process", process}};
}
// "turn over a card" (or the card given).
json turn_over(json what) {
  return {{"predicate_type", "command"},
          {"return_type", "error_descriptor"},
          {"process",
           {{"kind", "caused_motion"}, {"action", "turn_over"}, {"acted_upon", std::move(what)}}}};
}
json motion(const std::string& action) {
  return {{"predicate_type", "command"},
          {"return_type", "error_descriptor"},
          {"process", {{"kind", "motion"}, {"action", action}}}};
}
json query(json predication, const std::string& return_type, const std::string& wh = "") {
  json q{{"predicate_type", "query"},
         {"return_type", return_type},
         {"query", {{"predication", std::move(predication)}}}};
  if (!wh.empty()) q["query"]["specific_wh"] = wh;
  return q;
}
json fragment(json d) {
  return {{"predicate_type", "fragment"}, {"return_type", "error_descriptor"}, {"fragment", d}};
}

std::string top_of(const SolitaireApplication& app, int column) {
  const auto& pile = app.game().state.tableau[static_cast<std::size_t>(column - 1)];
  return pile.empty() ? "--" : solitaire::short_name(pile.back().card);
}

// The task's reply file over the table tests' tiny grammar (the wording needs no grammar
// of its own), compiled once per language.
const reply::Replies& words(const std::string& lang) {
  static std::map<std::string, reply::Replies> loaded;
  if (auto it = loaded.find(lang); it != loaded.end()) return it->second;
  const fs::path src(CONSTRUE_SOURCE_DIR);
  // A folder of this process's own: the test cases run as processes side by side.
  const fs::path dir = fs::temp_directory_path() /
                       ("construe-sol-replies-" + lang + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(src / "tests" / "data" / "table" / "tiny", dir, fs::copy_options::recursive);
  std::ofstream(dir / "tiny.prefs", std::ios::app)
      << "REPLY_PATH = "
      << (src / "grammars" / (lang + "-solitaire") / (lang + "-solitaire.replies")).string()
      << "\n";
  std::string diagnostics;
  auto table = testing::compile_table((dir / "tiny.prefs").string(), &diagnostics);
  fs::remove_all(dir);
  INFO(diagnostics);
  REQUIRE(table.has_value());
  return loaded.emplace(lang, reply::load_replies(*table)).first->second;
}

std::string say(const app::Outcome& o, const std::string& lang = "en") {
  return reply::render(words(lang), o.said);
}

}  // namespace

TEST_CASE("solitaire: a legal move, worded in English and Spanish", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  const app::Outcome o =
      run(app, move_card(named("6H"), card({{"rank", "seven"}}, "definite", "black")));
  REQUIRE(o.status == app::Status::done);
  CHECK(top_of(app, 4) == "6H");
  CHECK(say(o) == "I moved the six of hearts onto the seven of clubs.");
  CHECK(say(o, "es") == "Muevo el seis de corazones sobre el siete de tréboles.");
  // The card moved and the card it went onto are grounded for later pronouns.
  REQUIRE(o.grounded.size() == 2);
  CHECK(o.grounded[0].object == "6H");
  CHECK(o.grounded[1].object == "7C");
}

TEST_CASE("solitaire: refusals name the rule, and leave the game as it was", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  const solitaire::State before = app.game().state;
  SECTION("a column card goes on one of the other colour") {
    const app::Outcome o = run(app, move_card(named("5D"), named("6H")));
    CHECK(o.status == app::Status::refused);
    CHECK(say(o) ==
          "I can't move the five of diamonds onto the six of hearts: a card goes on one "
          "of the other colour.");
    CHECK(say(o, "es") ==
          "No puedo mover el cinco de diamantes sobre el seis de corazones: una "
          "carta va sobre una de otro color.");
  }
  SECTION("a column card goes on the next higher rank") {
    const app::Outcome o = run(app, move_card(named("5D"), named("7C")));
    CHECK(say(o) ==
          "I can't move the five of diamonds onto the seven of clubs: a card goes on "
          "one a rank higher.");
  }
  SECTION("an empty column takes only a king; a foundation its suit from the ace") {
    CHECK(say(run(app, move_card(named("2D"), named("foundation:D", "foundation")))) ==
          "I can't move the two of diamonds onto the diamonds foundation: the two of diamonds "
          "is not the next card for the diamonds foundation.");
    CHECK(say(run(app, move_card(named("AS"), named("foundation:H", "foundation")))) ==
          "I can't move the ace of spades onto the hearts foundation: the hearts foundation "
          "takes only its own suit.");
  }
  SECTION("a card under another cannot be moved onto") {
    run(app, move_card(named("6H"), named("7C")));
    const app::Outcome o = run(app, move_card(named("5D"), named("7C")));
    CHECK(o.status == app::Status::refused);
    CHECK(say(o) ==
          "I can't move the five of diamonds onto the seven of clubs: the seven of "
          "clubs is not on top of its pile.");
    return;
  }
  CHECK(app.game().state == before);
}

TEST_CASE("solitaire: the foundation of the card's suit, and the only legal target",
          "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  json foundation{{"type", "foundation"}, {"givenness", "definite"}, {"number", "singular"}};
  const app::Outcome o = run(app, move_card(card({{"rank", "ace"}}), foundation));
  REQUIRE(o.status == app::Status::done);
  CHECK(app.game().state.foundations[3].size() == 1);
  CHECK(say(o) == "I moved the ace of spades onto the spades foundation.");
  // With no goal, 6H has one legal target: the seven of clubs.
  const app::Outcome alone = run(app, move_card(named("6H")));
  REQUIRE(alone.status == app::Status::done);
  CHECK(top_of(app, 4) == "6H");
}

TEST_CASE("solitaire: draw, recycle, undo and turn over", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  const app::Outcome drew = run(app, motion("draw"));
  REQUIRE(drew.status == app::Status::done);
  REQUIRE(app.game().state.waste.size() == 1);
  const std::string top = solitaire::short_name(app.game().state.waste.back().card);
  CHECK(drew.said.front().parts.front().names == std::vector<std::string>{top});
  CHECK(say(drew).rfind("I drew the ", 0) == 0);

  const app::Outcome undone = run(app, motion("undo"));
  REQUIRE(undone.status == app::Status::done);
  CHECK(app.game().state.waste.empty());
  CHECK(say(undone) == "I took back the last move.");
  CHECK(run(app, motion("undo")).status == app::Status::refused);

  // Moving 6H off column 2 leaves a face-down card there: "turn over a card" turns it.
  run(app, move_card(named("6H"), named("7C")));
  const json turn = turn_over(card({}, "indefinite"));
  const app::Outcome turned = run(app, turn);
  REQUIRE(turned.status == app::Status::done);
  CHECK(app.game().state.tableau[1].back().face_up);
  CHECK(say(turned).rfind("I turned over the ", 0) == 0);
  // Nothing is face down on top now.
  const app::Outcome again = run(app, turn);
  CHECK(again.status == app::Status::refused);
  CHECK(say(again) ==
        "I can't turn over a card: the cards on top of the columns are already "
        "face up.");
}

TEST_CASE("solitaire: turn over a card asks which column when several could be turned",
          "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  json foundation{{"type", "foundation"}, {"givenness", "definite"}, {"number", "singular"}};
  run(app, move_card(named("6H"), named("7C")));
  run(app, move_card(named("AS"), foundation));
  const json turn = turn_over(card({}, "indefinite"));
  const app::Outcome asked = run(app, turn);
  REQUIRE(asked.status == app::Status::clarify);
  CHECK(say(asked) == "Which column do you mean: the second column or the fifth column?");
  const app::Outcome turned = run(app, fragment(column(5)));
  REQUIRE(turned.status == app::Status::done);
  CHECK(app.game().state.tableau[4].back().face_up);
  CHECK_FALSE(app.game().state.tableau[1].back().face_up);
  CHECK(turned.ntuple["process"]["acted_upon"]["referent"] == "column:5");
}

TEST_CASE("solitaire: a face-down card cannot be referred to", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  // The seed's stock and face-down cards: any card not on a column's top.
  const solitaire::Card hidden = app.game().state.tableau[6].front().card;
  const app::Outcome o =
      run(app, query({{"protagonist", named(solitaire::short_name(hidden))}}, "location", "where"));
  CHECK(o.status == app::Status::refused);
  CHECK(o.said.front().kind == outcome::Kind::card_hidden);
}

TEST_CASE("solitaire: where, which and yes/no questions", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  const app::Outcome where =
      run(app, query({{"protagonist", card({{"rank", "king"}})}}, "location", "where"));
  REQUIRE(where.status == app::Status::answered);
  CHECK(say(where) == "The king of diamonds is in the third column.");
  CHECK(say(where, "es") == "El rey de diamantes está en la tercera columna.");

  json movable{{"type", "card"},
               {"givenness", "wh"},
               {"number", "plural"},
               {"features", {{"state", "movable"}}}};
  const app::Outcome which = run(app, query({{"protagonist", movable}}, "object_list", "which"));
  REQUIRE(which.status == app::Status::answered);
  CHECK(which.answer["objects"] == json::array({"6H", "AS"}));
  CHECK(say(which) == "The six of hearts and the ace of spades.");

  // "is the seven of clubs on top of a column?"
  json column_any{{"type", "column"}, {"givenness", "indefinite"}, {"number", "singular"}};
  const app::Outcome on_top =
      run(app, query({{"protagonist", named("7C")},
                      {"relation", {{"relation", "on_top_of"}, {"object", column_any}}}},
                     "boolean"));
  CHECK(on_top.answer["value"] == true);
  CHECK(say(on_top) == "Yes, the seven of clubs is on top of the fourth column.");

  // "is the ace of spades free?", "is the five of diamonds black?"
  const app::Outcome free = run(app, query({{"protagonist", named("AS")},
                                            {"property", {{"name", "state"}, {"value", "free"}}}},
                                           "boolean"));
  CHECK(free.answer["value"] == true);
  CHECK(say(free) == "Yes, the ace of spades is free.");
  CHECK(say(free, "es") == "Sí, el as de picas está libre.");
  const app::Outcome not_free = run(
      app,
      query({{"protagonist", named("KD")}, {"property", {{"name", "state"}, {"value", "free"}}}},
            "boolean"));
  CHECK(say(not_free) == "No, the king of diamonds is not free.");
  const app::Outcome black = run(app, query({{"protagonist", named("5D")},
                                             {"property", {{"name", "color"}, {"value", "black"}}}},
                                            "boolean"));
  CHECK(black.answer["value"] == false);
  CHECK(say(black) == "No, the five of diamonds is not black (it is red).");

  // "is there an empty column?"
  json empty{{"type", "column"},
             {"givenness", "indefinite"},
             {"number", "singular"},
             {"features", {{"state", "empty"}}}};
  CHECK(run(app, query({{"protagonist", empty}}, "boolean")).answer["value"] == false);
}

TEST_CASE("solitaire: a description that fits several cards asks back", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  // One red six can be seen: no question; it goes to its only target, the seven of clubs.
  const app::Outcome six = run(app, move_card(card({{"rank", "six"}}, "definite", "red")));
  REQUIRE(six.status == app::Status::done);

  const app::Outcome red =
      run(app, query({{"protagonist", card({}, "definite", "red")}}, "location", "where"));
  REQUIRE(red.status == app::Status::clarify);
  REQUIRE(red.pending);
  CHECK(red.pending->candidates == std::vector<std::string>{"5D", "KD", "6H", "2D", "9D"});
  CHECK(say(red) ==
        "Which red card do you mean: the five of diamonds, the king of diamonds, "
        "the six of hearts, the two of diamonds or the nine of diamonds?");

  // "the one in the third column"
  json in_third{{"type", "card"},
                {"givenness", "definite"},
                {"number", "singular"},
                {"anaphoric_one", true},
                {"location", {{"relation", "in"}, {"object", column(3)}}}};
  const app::Outcome answered = run(app, fragment(in_third));
  REQUIRE(answered.status == app::Status::answered);
  CHECK(say(answered) == "The king of diamonds is in the third column.");
  CHECK(answered.ntuple["query"]["predication"]["protagonist"]["referent"] == "KD");
}

TEST_CASE("solitaire: the hearts one answers which red six", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  // The stock's top cards are 6C, then 6D: after two draws two red sixes can be seen.
  run(app, motion("draw"));
  run(app, motion("draw"));
  REQUIRE(solitaire::short_name(app.game().state.waste.back().card) == "6D");
  const app::Outcome asked =
      run(app, move_card(card({{"rank", "six"}}, "definite", "red"), named("7C")));
  REQUIRE(asked.status == app::Status::clarify);
  CHECK(say(asked) == "Which red six do you mean: the six of hearts or the six of diamonds?");
  json hearts_one{{"type", "card"},
                  {"givenness", "definite"},
                  {"number", "singular"},
                  {"anaphoric_one", true},
                  {"features", {{"suit", "hearts"}}}};
  const app::Outcome done = run(app, fragment(hearts_one));
  REQUIRE(done.status == app::Status::done);
  CHECK(top_of(app, 4) == "6H");
}

TEST_CASE("solitaire: the reference query finds what a pronoun or one may mean",
          "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  const ReferenceQuery refs = app.reference_query(isa);
  auto d = request::object_from_json(card({{"rank", "seven"}}), "/x");
  REQUIRE(d);
  CHECK(refs(d.value()) == std::vector<std::string>{"7C"});
  auto third = request::object_from_json(column(3), "/x");
  REQUIRE(third);
  CHECK(refs(third.value()) == std::vector<std::string>{"column:3"});
  // "move it to the fourth column" once the discourse has bound "it" to the king.
  json it = named("KD");
  it["pronoun"] = "personal";
  const app::Outcome o = run(app, move_card(it, column(4), "in"));
  CHECK(o.status == app::Status::refused);
  CHECK(say(o) == "I can't move it to the fourth column: a card goes on one a rank higher.");
}

TEST_CASE("solitaire: undo through snapshots, and the views", "[app][solitaire]") {
  SolitaireApplication app = game_2026();
  const app::Snapshot start = app.snapshot();
  run(app, move_card(named("6H"), named("7C")));
  CHECK(top_of(app, 4) == "6H");
  app.restore(start);
  CHECK(top_of(app, 4) == "7C");
  CHECK(app.state_json() == solitaire::state_to_json(solitaire::deal(2026)));
  const std::string table = app.state_table(words("en"));
  CHECK(table.rfind("## 24", 0) == 0);
  const std::string svg = app.picture(words("en"), {"1 · draw", "I drew <it>."});
  CHECK(svg.find("<title>1 · draw</title><desc>I drew &lt;it&gt;.</desc>") != std::string::npos);
  CHECK(app.banner_lines(words("en")).size() == 9);
  CHECK(app.speaker({}, json::object()).empty());
}

TEST_CASE("solitaire: the last card up wins the game", "[app][solitaire]") {
  json state{{"format", "construe-klondike-state"},
             {"version", 1},
             {"draw", 1},
             {"stock", json::array()},
             {"waste", json::array()}};
  const char* ranks[] = {"A", "2", "3", "4", "5", "6", "7", "8", "9", "10", "J", "Q", "K"};
  for (const char* suit : {"C", "D", "H", "S"}) {
    json pile = json::array();
    for (const char* r : ranks) {
      if (std::string(suit) == "S" && std::string(r) == "K") continue;
      pile.push_back(std::string(r) + suit);
    }
    state["foundations"][suit] = pile;
  }
  state["tableau"] = json::array({json::array({{{"card", "KS"}, {"up", true}}})});
  for (int c = 1; c < 7; ++c)
    state["tableau"].push_back(json::array());
  auto parsed = solitaire::state_from_json(state);
  REQUIRE(parsed);
  SolitaireApplication app(solitaire::Game{parsed.value(), {}});
  json foundation{{"type", "foundation"}, {"givenness", "definite"}, {"number", "singular"}};
  const app::Outcome o = run(app, move_card(named("KS"), foundation));
  REQUIRE(o.status == app::Status::done);
  REQUIRE(o.said.size() == 2);
  CHECK(o.said[1].kind == outcome::Kind::game_won);
  CHECK(say(o) ==
        "I moved the king of spades onto the spades foundation. All the cards are on "
        "the foundations: you have won!");
}

TEST_CASE("solitaire: the task's state files", "[app][solitaire]") {
  const fs::path dir =
      fs::temp_directory_path() / ("construe-sol-states-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto made = solitaire::factory(solitaire::default_state_path({}));
  REQUIRE(made);
  auto app = made.value()();
  REQUIRE(app);
  CHECK(app.value()->task() == "solitaire");
  CHECK(app.value()->state_json() == solitaire::state_to_json(solitaire::deal(2026)));
  std::ofstream(dir / "bad.json")
      << R"({"format": "construe-klondike-deal", "version": 1, "seed": -3, "draw": 1})";
  auto bad = solitaire::factory(dir / "bad.json");
  REQUIRE_FALSE(bad);
  CHECK(bad.error().message.find("seed") != std::string::npos);
  std::ofstream(dir / "state.json") << solitaire::state_to_json(solitaire::deal(7)).dump();
  auto state = solitaire::factory(dir / "state.json");
  REQUIRE(state);
  CHECK(state.value()().value()->state_json() == solitaire::state_to_json(solitaire::deal(7)));
  fs::remove_all(dir);
}
