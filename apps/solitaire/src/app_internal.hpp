// Shared by the solitaire application's own files (not part of its interface): the game's
// objects as descriptors see them, resolution, and the verdicts of commands and questions.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "construe/app/application.hpp"
#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire::detail {

using request::Givenness;
using request::LocationDescriptor;
using request::Number;
using request::ObjectDescriptor;
using request::Predication;
using request::Process;
using request::Relation;

// The names the solitaire templates give types and features (grammars/solitaire): the
// n-tuples' words, in one place.
namespace words {
inline constexpr std::string_view card = "card";
inline constexpr std::string_view column = "column";
inline constexpr std::string_view foundation = "foundation";
inline constexpr std::string_view stock = "stock";
inline constexpr std::string_view waste = "waste";
inline constexpr std::string_view rank = "rank";
inline constexpr std::string_view suit = "suit";
inline constexpr std::string_view state = "state";
inline constexpr std::string_view position = "position";
inline constexpr std::string_view color = "color";
inline constexpr std::string_view face_up = "face_up";
inline constexpr std::string_view face_down = "face_down";
inline constexpr std::string_view free = "free";
inline constexpr std::string_view movable = "movable";
inline constexpr std::string_view empty = "empty";
inline constexpr std::string_view red = "red";
inline constexpr std::string_view black = "black";
// The action words of processes.
inline constexpr std::string_view move = "move";
inline constexpr std::string_view put = "put";
inline constexpr std::string_view place = "place";
inline constexpr std::string_view draw = "draw";
inline constexpr std::string_view turn_over = "turn_over";
inline constexpr std::string_view undo = "undo";
}  // namespace words

// The data names of ranks and suits as the templates' features give them ("five", "hearts").
std::string_view rank_name(Rank r);
std::string_view suit_name(Suit s);

// One object a description can pick out: a card (face up where it can be seen) or a pile.
struct Thing {
  std::string name;  // "5H", "column:3", "foundation:H", "stock", "waste"
  std::string type;  // the templates' type: card, column, foundation, stock, waste
  std::string color;
  std::map<std::string, std::string, std::less<>> features;  // rank, suit, position
  std::vector<std::string> states;                           // face_up, free, movable, empty
  std::optional<Card> card;
  PileRef pile;           // a card's pile, or the pile itself
  std::size_t index = 0;  // a card's place in its pile, 0 the bottom
  bool top = false;       // a card on top of its pile
  bool visible = true;    // a face-up card not covered on the waste or a foundation
};

// Every card (face-down and covered ones not visible) and every pile, in layout order.
std::vector<Thing> things(const State& s);
const Thing* thing_named(const std::vector<Thing>& all, std::string_view name);

using Isa = app::TypeOracle;

// The objects a descriptor fits among the visible ones, whatever its givenness; landmarks
// of its location fit any of their candidates.
// With `hidden`, the cards that cannot be seen count too.
std::vector<const Thing*> fitting(const ObjectDescriptor& d, const std::vector<Thing>& all,
                                  const Isa& isa, bool hidden = false);

// Whether a card stands in the relation (on, on_top_of, in) to a card or a pile.
bool related(Relation r, const Thing& t, const Thing& mark);

// What a descriptor came to: the objects meant, or a phrase to say instead (and the
// ambiguity, when it asks back).
struct Ambiguous {
  std::string pointer;
  std::vector<std::string> candidates;
  ObjectDescriptor described;
};
struct Verdict {
  app::Status status = app::Status::done;
  app::Phrase said;
  nlohmann::json answer;
  std::optional<Ambiguous> ambiguous;
};
Verdict refused(app::Phrase said);
Verdict failed(app::Phrase said);
Verdict done(app::Phrase said);
Verdict answered(app::Phrase said, nlohmann::json answer);
app::Phrase because_of(outcome::Kind k, app::Phrase reason);
app::Phrase with_detail(outcome::Kind k, std::string detail);

// The context of one request: the game, the type oracle and the descriptors grounded.
struct Context {
  Game& game;
  const Isa& isa;
  std::vector<app::Grounding> grounded;
};

// The objects meant: definite singular -> exactly one (else a question back), indefinite ->
// the first that fits, plural or wh -> all; none fits -> unknown, or card_hidden when the
// description names a card that lies face down or covered.
std::variant<std::vector<const Thing*>, Verdict> meant(const ObjectDescriptor& d,
                                                       const std::vector<Thing>& all, Context& ctx);

// How a reply refers to an object: by its name (the reply file words it), or as the
// pronoun that picked it out.
using Mention = solver::Mention;
Mention named(const Thing& t);
Mention mention(const ObjectDescriptor& d, const Thing& t);
// A place as a reply says it: the relation to one object ("onto the six of spades", "in
// the third column").
LocationDescriptor place_of(Relation r, const Thing& landmark);
// Where a card lies, as a place: in a column, on a foundation, the waste or the stock.
LocationDescriptor where_is(const Thing& card, const std::vector<Thing>& all);

// What a predication comes to: whether it holds, and the statement that says what is so
// ("the ace of spades is free").
struct Truth {
  bool value = false;
  app::Phrase statement;
};

// app_commands.cpp: one process, played on ctx.game (a refusal may leave earlier steps
// played: the caller restores the game).
Verdict run_process(const Process& p, Context& ctx);
// app_questions.cpp
std::variant<Truth, Verdict> evaluate(const Predication& p, Context& ctx);
Verdict answer_query(const request::Query& q, Context& ctx);
Verdict answer_assertion(const Predication& p, Context& ctx);

}  // namespace construe::solitaire::detail
