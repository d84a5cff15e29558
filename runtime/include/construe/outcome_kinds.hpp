// The kinds of outcome the solver reports and the slots each one carries: the contract
// between the solver (which fills them), a grammar's reply file (which words them, checked
// by ecgc) and the reply stage (which renders them). docs/replies.md lists them with their
// meaning. A kind is only ever added at the end, so that compiled tables keep their ids.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace construe::outcome {

enum class Slot : std::uint32_t {
  subject,      // a referent: what a statement is about, or who acted
  object,       // a referent: what was pushed or named
  other,        // a referent: a second object (a landmark, a blocker)
  description,  // an object descriptor: what was asked for, or a category
  actual_kind,  // an object descriptor: what the object really is
  place,        // a location descriptor: a goal or a relation
  heading,      // a heading
  side,         // a heading: the side or wall
  distance,     // metres
  size,         // metres: the subject's size, or a gap
  other_size,   // metres: the other object's size
  position,     // a point
  names,        // object names (or other words), listed with "and"
  candidates,   // object names, listed with "or"
  count,        // a whole number
  value,        // a property word: a colour, a size class, a degree
  actual,       // a property word: what the object really has
  detail,       // technical text (an n-tuple pointer and message); never translated
  parts,        // nested outcomes: clauses, actors, statements
  because,      // nested outcomes: the statement a reply gives as its reason
};
inline constexpr std::uint32_t kSlotCount = 20;

inline constexpr std::array<std::string_view, kSlotCount> kSlotNames{
    "subject", "object",   "other",  "description", "actual_kind", "place",  "heading",
    "side",    "distance", "size",   "other_size",  "position",    "names",  "candidates",
    "count",   "value",    "actual", "detail",      "parts",       "because"};

using SlotSet = std::uint32_t;
constexpr SlotSet slots() {
  return 0;
}
template <class... Rest>
constexpr SlotSet slots(Slot s, Rest... rest) {
  return (SlotSet{1} << static_cast<std::uint32_t>(s)) | slots(rest...);
}

// What the solver did, found or could not do. The comment of each is its English wording.
enum class Kind : std::uint32_t {
  // ---- sentences after a command
  done,              // OK, {parts}.
  acted,             // I {parts}                       (the robot spoken to)
  robot_acted,       // {subject} {parts}               (one of several robots)
  conditional_done,  // {because}, so {parts}.
  conditional_not,   // I did nothing, because {because}.
  // ---- clauses of what a robot did
  moved_to,         // moved {place}
  moved_by,         // moved {distance} {heading}
  pushed_by,        // pushed {object} {distance} {heading}
  pushed_around,    // pushed {object} {distance} {heading}, going around {other}
  pushed_to,        // pushed {object} {place}
  pushed_to_wall,   // pushed {object} {heading} until it stopped at the {side} wall, after ...
  pushed_stuck,     // pushed {object} {distance}, but it got stuck
  pushed_stuck_on,  // pushed {object} {distance}, but it got stuck against {other}
  left_in_place,    // left {object} where it was, {place}
  stopped,          // stopped
  step_skipped,     // did nothing more, because {because}
  step_since,       // {parts}, since {because}
  serial,           // {parts} (one after another)
  together,         // {parts} (each member of a group)
  // ---- refusals
  no_robot,             // There is no robot here to do that.
  not_a_robot,          // {subject} is not a robot.
  cannot_move_itself,   // {subject} cannot move by itself.
  cannot_push_robot,    // I can't push {object}.
  push_no_room_behind,  // I can't push {object} {heading}: there is no room for me on its {side}
                        // side.
  push_no_room_at,     // I can't push {object} {distance} {heading}: there is no room for it at ...
  push_no_way_around,  // I can't push {object} {heading}: I can't find a way around {other}.
  push_no_way,         // I can't push {object} {heading}: I can't find a way around what is ...
  push_cannot_reach,   // I can't get behind {object} to push it {heading}.
  push_goal_outside,   // I can't push {object} {place}: that is outside the room.
  push_goal_no_room,   // I can't push {object} {place}: there is no room or no way.
  no_path,             // I can't find a way to {position}.
  got_stuck,           // I got stuck on my way to {position}.
  cannot_move_to,      // I can't move {place}: {because}.
  cannot_move_by,      // I can't move {distance} {heading}: {because}.
  why_outside,         // that is outside the room
  why_near_wall,       // it is too close to the wall
  why_occupied,        // {other} is there
  why_too_close,       // it is too close to {other}
  why_no_room,         // there is no room
  why_no_way_there,    // I can't find a way there
  why_no_way,          // I can't find a way
  unknown,             // Sorry, I don't know what '{description}' is.
  // ---- clarification
  clarify,          // Which {description} do you mean: {candidates}?
  not_one_of_them,  // That is not one of them.
  none_of_them,     // None of them is {description}.
  no_question,      // There is no question of mine that '{description}' answers.
  bad_answer,       // I can't use that answer: {detail}.
  // ---- what the language side could not make a request of
  not_understood,   // Sorry, I did not understand that.
  not_found,        // Sorry, I did not understand that: I could not find {names}.
  say_something,    // Please say something.
  unreadable,       // Sorry, I cannot read that: {detail}.
  out_of_time,      // Sorry, I ran out of time on that sentence.
  limit_stopped,    // Sorry, that sentence is too much for me: my {detail} limit stopped me.
  unknown_word,     // Sorry, I don't know the word {names}.
  unknown_words,    // Sorry, I don't know the words {names}.
  analysis_failed,  // Sorry, I could not understand that: {detail}.
  understood_part,  // Sorry, I understood only parts of that: I could not fit {names} in ...
  // ---- n-tuples the solver cannot use
  bad_ntuple,         // I can't use this n-tuple: {detail}.
  no_direction,       // The n-tuple asks to move but says neither where nor which way ({detail}).
  no_theme,           // The n-tuple asks to move something but not what ({detail}).
  no_push_direction,  // The n-tuple asks to push but says neither where nor which way ({detail}).
  no_property_value,  // Sorry, I can't tell what {value} to check for.
  unknown_question,   // Unknown question.
  internal,           // internal: {detail}
  // ---- answers
  exists_one,       // Yes, there is {description}.
  exists_just_one,  // Yes, there is just one.
  exists_many,      // Yes, there are {count} {description}.
  exists_none,      // No, I see no {description}.
  yes,              // Yes, {because}.
  no,               // No, {because}.
  assert_yes,       // Yes, that's right: {because}.
  assert_no,        // No, {because}.
  which_none,       // None.
  which,            // {names}.
  count_none,       // There are none.
  count_one,        // There is 1.
  count_many,       // There are {count}.
  answer,           // {parts}.
  located,          // {subject} is at {position}
  color_of,         // {subject} is {value}
  no_color_of,      // {subject} has no colour
  size_of,          // {subject} is {value} ({size})
  // ---- statements (conditions, yes/no questions, assertions)
  is_color,             // {subject} is {value}
  is_not_color,         // {subject} is not {value} (it is {actual})
  is_not_colored,       // {subject} is not {value} (it has no colour)
  is_extreme,           // {subject} is {description}
  is_not_extreme,       // {subject} is not {description} ({other} is)
  is_size,              // {subject} is {value}
  is_not_size,          // {subject} is not {value} (it is {actual}, {size})
  in_relation,          // {subject} is {place}
  in_relation_gap,      // {subject} is {place} ({size} apart)
  not_in_relation,      // {subject} is not {place}
  not_in_relation_gap,  // {subject} is not {place} ({size} away)
  compared,             // {subject} ({size}) is {value} than {other} ({other_size})
  not_compared,         // {subject} ({size}) is not {value} than {other} ({other_size})
  is_category,          // {subject} is {description}
  is_not_category,      // {subject} is not {description} (it is {actual_kind})
  there_is,             // there is {subject}
  all_of,               // {parts} (a statement of each of several objects)
  // ---- the chat's own commands (ecg chat: :why, :undo, :save, :lang, :reset, :quit)
  chat_nothing_said,     // Nothing has been said yet.
  chat_undone,           // OK, the world is back as it was before the last command.
  chat_nothing_to_undo,  // There is nothing to undo.
  chat_which_file,       // Which file? :save FILE
  chat_saved,            // Saved the dialog to {detail} (replay: ecg chat --script {detail}).
  chat_cannot_write,     // Sorry, I can't write {detail}.
  chat_bye,              // Bye.
  chat_speaking,         // Speaking English; :lang en or :lang es switches.
  chat_switched,         // Now speaking English; the world goes on as it is (undo starts afresh).
  chat_cannot_switch,    // Sorry, I can't switch to {names}: {detail}.
  chat_reset,            // The world is back to its start; the dialog starts afresh.
  chat_cannot_reset,     // Sorry, I can't reset the world: {detail}.
  chat_unknown_command,  // I don't know the command {names}; :help lists the commands.
  // ---- clauses of what a robot was told not to do (nothing moved)
  wont_move,  // won't move
  wont_push,  // won't push {object}
  wont_do,    // won't do that
  // ---- answers about the robot spoken to
  located_self,  // I am at {position}
  // ---- clauses of a turn in place
  turned_to,      // turned to face {heading}
  turned_left,    // turned left
  turned_right,   // turned right
  turned_around,  // turned around
  turned_toward,  // turned to face {object}
  // ---- refusals to go back
  not_moved_yet,  // I haven't moved yet.
  no_start,       // I don't know where I started.
  // ---- why the specializer made no request of an analysis (request::Unmatched)
  no_meaning,      // Sorry, I found no meaning in that.
  no_template,     // Sorry, I understood the words, but not what you want me to do.
  required_field,  // Sorry, I understood only part of what you want me to do.
  // ---- what a robot was told not to do, continued
  wont_turn,  // won't turn
  // ---- how far one thing is from another (footprints, edge to edge)
  distance_from,       // {subject} is {distance} from {other}
  distance_self_from,  // I am {distance} from {other}
  // ---- what the robot carried out (the clauses of the last command done)
  did,                // {parts}.
  did_nothing,        // I haven't done anything yet.
  doing_nothing,      // Nothing now; before this, {parts}.
  doing_nothing_yet,  // Nothing now; I haven't done anything yet.
  // ---- a push whose goal is the object itself, continued
  push_onto_itself,  // I can't push {object} {place}: they are the same object.
  // ---- the card game (task "solitaire"): clauses of what was done
  card_moved,   // moved {object} {place}
  cards_moved,  // moved {object} and the {count} cards on it {place}
  drew,         // drew {names}
  recycled,     // turned the waste over to make a new stock
  turned_over,  // turned over {object}
  undid,        // took back the last move
  game_won,     // All the cards are on the foundations: you have won!
  // ---- refusals of the card game
  cannot_move_card,  // I can't move {object} {place}: {because}.
  cannot_draw,       // I can't draw: {because}.
  cannot_turn_over,  // I can't turn over {object}: {because}.
  card_hidden,       // {subject} is face down: I can't see it.
  no_move_to_undo,   // There is no move to take back.
  no_target,         // {object} can go nowhere now.
  // ---- the rules that forbid a move (the reason of a refusal)
  rule_empty_pile,          // {subject} is empty
  rule_no_such_cards,       // {subject} does not hold that many cards
  rule_face_down,           // {subject} is face down
  rule_not_on_top,          // {subject} is not on top of its pile
  rule_already_face_up,     // {subject} is already face up
  rule_same_pile,           // {subject} is already there
  rule_not_a_target,        // nothing is put on {subject}
  rule_alternating_colour,  // {object} and {other} are the same colour
  rule_one_lower,           // {object} is not one lower than {other}
  rule_king_on_empty,       // only a king goes to an empty column
  rule_wrong_suit,          // {other} takes only its own suit
  rule_next_rank,           // {object} is not the next card for {other}
  // ---- answers of the card game
  lacks_state,  // {subject} is not {value} (a state: "the ace of spades is not free")
  has_state,    // {subject} is {value} (a state: "the ace of spades is free")
};

struct KindInfo {
  std::string_view name;
  SlotSet slots;
  // The task whose application reports it ("robot", "solitaire"), or "" for the kinds the
  // dialog engine and every task report (clarification, what was not understood, answers,
  // the chat's own). A reply file words the shared kinds and those of its task.
  std::string_view task = "";
};

// The tasks a kind may belong to, and whose reply files say so (`setting task = NAME`).
inline constexpr std::array<std::string_view, 2> kTasks{"robot", "solitaire"};

using S = Slot;
inline constexpr std::array kKinds{
    KindInfo{"done", slots(S::parts)},
    KindInfo{"acted", slots(S::parts)},
    KindInfo{"robot_acted", slots(S::subject, S::parts), "robot"},
    KindInfo{"conditional_done", slots(S::because, S::parts)},
    KindInfo{"conditional_not", slots(S::because)},
    KindInfo{"moved_to", slots(S::place), "robot"},
    KindInfo{"moved_by", slots(S::distance, S::heading), "robot"},
    KindInfo{"pushed_by", slots(S::object, S::distance, S::heading), "robot"},
    KindInfo{"pushed_around", slots(S::object, S::distance, S::heading, S::other), "robot"},
    KindInfo{"pushed_to", slots(S::object, S::place), "robot"},
    KindInfo{"pushed_to_wall", slots(S::object, S::heading, S::side, S::distance), "robot"},
    KindInfo{"pushed_stuck", slots(S::object, S::distance), "robot"},
    KindInfo{"pushed_stuck_on", slots(S::object, S::distance, S::other), "robot"},
    KindInfo{"left_in_place", slots(S::object, S::place), "robot"},
    KindInfo{"stopped", slots(), "robot"},
    KindInfo{"step_skipped", slots(S::because)},
    KindInfo{"step_since", slots(S::parts, S::because)},
    KindInfo{"serial", slots(S::parts)},
    KindInfo{"together", slots(S::parts)},
    KindInfo{"no_robot", slots(), "robot"},
    KindInfo{"not_a_robot", slots(S::subject), "robot"},
    KindInfo{"cannot_move_itself", slots(S::subject), "robot"},
    KindInfo{"cannot_push_robot", slots(S::object), "robot"},
    KindInfo{"push_no_room_behind", slots(S::object, S::heading, S::side), "robot"},
    KindInfo{"push_no_room_at", slots(S::object, S::distance, S::heading, S::position), "robot"},
    KindInfo{"push_no_way_around", slots(S::object, S::heading, S::other), "robot"},
    KindInfo{"push_no_way", slots(S::object, S::heading), "robot"},
    KindInfo{"push_cannot_reach", slots(S::object, S::heading), "robot"},
    KindInfo{"push_goal_outside", slots(S::object, S::place), "robot"},
    KindInfo{"push_goal_no_room", slots(S::object, S::place), "robot"},
    KindInfo{"no_path", slots(S::position), "robot"},
    KindInfo{"got_stuck", slots(S::position), "robot"},
    KindInfo{"cannot_move_to", slots(S::place, S::because), "robot"},
    KindInfo{"cannot_move_by", slots(S::distance, S::heading, S::because), "robot"},
    KindInfo{"why_outside", slots(), "robot"},
    KindInfo{"why_near_wall", slots(), "robot"},
    KindInfo{"why_occupied", slots(S::other), "robot"},
    KindInfo{"why_too_close", slots(S::other), "robot"},
    KindInfo{"why_no_room", slots(), "robot"},
    KindInfo{"why_no_way_there", slots(), "robot"},
    KindInfo{"why_no_way", slots(), "robot"},
    KindInfo{"unknown", slots(S::description)},
    KindInfo{"clarify", slots(S::description, S::candidates)},
    KindInfo{"not_one_of_them", slots()},
    KindInfo{"none_of_them", slots(S::description)},
    KindInfo{"no_question", slots(S::description)},
    KindInfo{"bad_answer", slots(S::detail)},
    KindInfo{"not_understood", slots()},
    KindInfo{"not_found", slots(S::names)},
    KindInfo{"say_something", slots()},
    KindInfo{"unreadable", slots(S::detail)},
    KindInfo{"out_of_time", slots()},
    KindInfo{"limit_stopped", slots(S::detail)},
    KindInfo{"unknown_word", slots(S::names)},
    KindInfo{"unknown_words", slots(S::names)},
    KindInfo{"analysis_failed", slots(S::detail)},
    KindInfo{"understood_part", slots(S::names)},
    KindInfo{"bad_ntuple", slots(S::detail)},
    KindInfo{"no_direction", slots(S::detail), "robot"},
    KindInfo{"no_theme", slots(S::detail), "robot"},
    KindInfo{"no_push_direction", slots(S::detail), "robot"},
    KindInfo{"no_property_value", slots(S::value)},
    KindInfo{"unknown_question", slots()},
    KindInfo{"internal", slots(S::detail)},
    KindInfo{"exists_one", slots(S::description)},
    KindInfo{"exists_just_one", slots(S::description)},
    KindInfo{"exists_many", slots(S::description, S::count)},
    KindInfo{"exists_none", slots(S::description)},
    KindInfo{"yes", slots(S::because)},
    KindInfo{"no", slots(S::because)},
    KindInfo{"assert_yes", slots(S::because)},
    KindInfo{"assert_no", slots(S::because)},
    KindInfo{"which_none", slots()},
    KindInfo{"which", slots(S::names)},
    KindInfo{"count_none", slots()},
    KindInfo{"count_one", slots(S::count)},
    KindInfo{"count_many", slots(S::count)},
    KindInfo{"answer", slots(S::parts)},
    KindInfo{"located", slots(S::subject, S::position), "robot"},
    KindInfo{"color_of", slots(S::subject, S::value)},
    KindInfo{"no_color_of", slots(S::subject)},
    KindInfo{"size_of", slots(S::subject, S::value, S::size), "robot"},
    KindInfo{"is_color", slots(S::subject, S::value)},
    KindInfo{"is_not_color", slots(S::subject, S::value, S::actual)},
    KindInfo{"is_not_colored", slots(S::subject, S::value)},
    KindInfo{"is_extreme", slots(S::subject, S::description)},
    KindInfo{"is_not_extreme", slots(S::subject, S::description, S::other)},
    KindInfo{"is_size", slots(S::subject, S::value), "robot"},
    KindInfo{"is_not_size", slots(S::subject, S::value, S::actual, S::size), "robot"},
    KindInfo{"in_relation", slots(S::subject, S::place)},
    KindInfo{"in_relation_gap", slots(S::subject, S::place, S::size), "robot"},
    KindInfo{"not_in_relation", slots(S::subject, S::place)},
    KindInfo{"not_in_relation_gap", slots(S::subject, S::place, S::size), "robot"},
    KindInfo{"compared", slots(S::subject, S::size, S::value, S::other, S::other_size), "robot"},
    KindInfo{"not_compared", slots(S::subject, S::size, S::value, S::other, S::other_size),
             "robot"},
    KindInfo{"is_category", slots(S::subject, S::description)},
    KindInfo{"is_not_category", slots(S::subject, S::description, S::actual_kind)},
    KindInfo{"there_is", slots(S::subject)},
    KindInfo{"all_of", slots(S::parts)},
    KindInfo{"chat_nothing_said", slots()},
    KindInfo{"chat_undone", slots()},
    KindInfo{"chat_nothing_to_undo", slots()},
    KindInfo{"chat_which_file", slots()},
    KindInfo{"chat_saved", slots(S::detail)},
    KindInfo{"chat_cannot_write", slots(S::detail)},
    KindInfo{"chat_bye", slots()},
    KindInfo{"chat_speaking", slots()},
    KindInfo{"chat_switched", slots()},
    KindInfo{"chat_cannot_switch", slots(S::names, S::detail)},
    KindInfo{"chat_reset", slots()},
    KindInfo{"chat_cannot_reset", slots(S::detail)},
    KindInfo{"chat_unknown_command", slots(S::names)},
    KindInfo{"wont_move", slots(), "robot"},
    KindInfo{"wont_push", slots(S::object), "robot"},
    KindInfo{"wont_do", slots()},
    KindInfo{"located_self", slots(S::position), "robot"},
    KindInfo{"turned_to", slots(S::heading), "robot"},
    KindInfo{"turned_left", slots(), "robot"},
    KindInfo{"turned_right", slots(), "robot"},
    KindInfo{"turned_around", slots(), "robot"},
    KindInfo{"turned_toward", slots(S::object), "robot"},
    KindInfo{"not_moved_yet", slots(), "robot"},
    KindInfo{"no_start", slots(), "robot"},
    KindInfo{"no_meaning", slots()},
    KindInfo{"no_template", slots()},
    KindInfo{"required_field", slots()},
    KindInfo{"wont_turn", slots(), "robot"},
    KindInfo{"distance_from", slots(S::subject, S::distance, S::other), "robot"},
    KindInfo{"distance_self_from", slots(S::distance, S::other), "robot"},
    KindInfo{"did", slots(S::parts)},
    KindInfo{"did_nothing", slots()},
    KindInfo{"doing_nothing", slots(S::parts)},
    KindInfo{"doing_nothing_yet", slots()},
    KindInfo{"push_onto_itself", slots(S::object, S::place), "robot"},
    KindInfo{"card_moved", slots(S::object, S::place), "solitaire"},
    KindInfo{"cards_moved", slots(S::object, S::count, S::place), "solitaire"},
    KindInfo{"drew", slots(S::names), "solitaire"},
    KindInfo{"recycled", slots(), "solitaire"},
    KindInfo{"turned_over", slots(S::object), "solitaire"},
    KindInfo{"undid", slots(), "solitaire"},
    KindInfo{"game_won", slots(), "solitaire"},
    KindInfo{"cannot_move_card", slots(S::object, S::place, S::because), "solitaire"},
    KindInfo{"cannot_draw", slots(S::because), "solitaire"},
    KindInfo{"cannot_turn_over", slots(S::object, S::because), "solitaire"},
    KindInfo{"card_hidden", slots(S::subject), "solitaire"},
    KindInfo{"no_move_to_undo", slots(), "solitaire"},
    KindInfo{"no_target", slots(S::object), "solitaire"},
    KindInfo{"rule_empty_pile", slots(S::subject), "solitaire"},
    KindInfo{"rule_no_such_cards", slots(S::subject), "solitaire"},
    KindInfo{"rule_face_down", slots(S::subject), "solitaire"},
    KindInfo{"rule_not_on_top", slots(S::subject), "solitaire"},
    KindInfo{"rule_already_face_up", slots(S::subject), "solitaire"},
    KindInfo{"rule_same_pile", slots(S::subject), "solitaire"},
    KindInfo{"rule_not_a_target", slots(S::subject), "solitaire"},
    KindInfo{"rule_alternating_colour", slots(S::object, S::other), "solitaire"},
    KindInfo{"rule_one_lower", slots(S::object, S::other), "solitaire"},
    KindInfo{"rule_king_on_empty", slots(), "solitaire"},
    KindInfo{"rule_wrong_suit", slots(S::object, S::other), "solitaire"},
    KindInfo{"rule_next_rank", slots(S::object, S::other), "solitaire"},
    KindInfo{"lacks_state", slots(S::subject, S::value), "solitaire"},
    KindInfo{"has_state", slots(S::subject, S::value), "solitaire"},
};
inline constexpr std::uint32_t kKindCount = static_cast<std::uint32_t>(Kind::has_state) + 1;
static_assert(kKinds.size() == kKindCount, "one KindInfo per Kind, in order");

constexpr const KindInfo& info(Kind k) {
  return kKinds[static_cast<std::uint32_t>(k)];
}
constexpr bool has_slot(Kind k, Slot s) {
  return (info(k).slots >> static_cast<std::uint32_t>(s)) & 1u;
}

constexpr std::optional<Kind> kind_named(std::string_view name) {
  for (std::uint32_t i = 0; i < kKindCount; ++i) {
    if (kKinds[i].name == name) return static_cast<Kind>(i);
  }
  return std::nullopt;
}
constexpr std::optional<Slot> slot_named(std::string_view name) {
  for (std::uint32_t i = 0; i < kSlotCount; ++i) {
    if (kSlotNames[i] == name) return static_cast<Slot>(i);
  }
  return std::nullopt;
}

// The features a wording may be chosen by ("say pushed_by [pronoun] = ..."), besides the
// genders a reply file declares: the clause is said of another robot than the one spoken
// to; the object (else the subject) is a pronoun; the main referent is plural.
inline constexpr std::array<std::string_view, 3> kFixedFeatures{"other", "pronoun", "plural"};

// The settings a reply file must give (docs/replies.md).
inline constexpr std::array<std::string_view, 7> kSettings{
    "decimal", "order", "point", "metres", "plural_suffix", "quote", "task"};
// The lists a reply file must give: "box1, box2 and box3", "box3 or box4", "a, then b".
inline constexpr std::array<std::string_view, 3> kLists{"and", "or", "then"};
// The texts of `ecg chat` itself a reply file must give (docs/replies.md, "The chat's
// texts"): its banner, help, language name, the :world table's headings, the captions of
// its pictures and page, and what it says of the files it writes.
inline constexpr std::array<std::string_view, 40> kChatTexts{
    "banner",        "robot_line",        "object_line",   "hint",          "help",
    "language",      "columns",           "page_title",    "start_caption", "start_scene",
    "turn_caption",  "after_turn",        "reset_scene",   "why_analysis",  "why_complete",
    "why_partial",   "why_none",          "why_cost",      "why_tree",      "why_semspec",
    "why_ntuple",    "legend_path",       "legend_pushed", "legend_robot",  "legend_grid",
    "you",           "picture",           "analysis",      "no_dot",        "pictures_written",
    "page_written",  "cannot_write_file", "is_folder",     "axis_x",        "axis_y",
    "compass_north", "tree_unknown_word", "tree_left_out", "tree_none",     "why_unknown_word"};
// The word classes of a reply file; a class is only added at the end (tables hold indices).
// "say KIND" gives a wording; "setting", "list" and "chat" the settings, lists and texts above;
// "name" how a reply refers to an object by its name ("name 5H = the five of hearts"),
// "feature" the word of a descriptor's feature value ("feature rank:five = five").
inline constexpr std::array<std::string_view, 15> kEntryClasses{
    "say",     "setting", "list",     "noun", "gender",      "adjective", "article", "pronoun",
    "heading", "relation", "goal",    "contraction", "chat", "name",      "feature"};

// The forms a slot may be asked for in ("{description:bare}"), besides the plain one.
constexpr bool form_allowed(Slot s, std::string_view form) {
  if (form.empty()) return true;
  switch (s) {
    case Slot::description:
    case Slot::actual_kind:
      return form == "bare";
    case Slot::place:
      return form == "goal";
    case Slot::names:
    case Slot::candidates:
      return form == "quoted";
    case Slot::parts:
    case Slot::because:
      return form == "then";
    default:
      return false;
  }
}

// A wording split into literal text and "{slot}" or "{slot:form}" references. `error` is
// set, and the pieces are incomplete, when a brace is not closed or a name is empty.
struct WordingPiece {
  std::string text;  // literal text, or the slot name
  std::string form;
  bool slot = false;
};
struct ParsedWording {
  std::vector<WordingPiece> pieces;
  std::string error;
};

inline ParsedWording parse_wording(std::string_view text) {
  ParsedWording out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('{', i);
    if (open != i) {
      out.pieces.push_back({std::string(text.substr(i, open - i)), "", false});
      if (open == std::string_view::npos) break;
    }
    const std::size_t close = text.find('}', open);
    if (close == std::string_view::npos) {
      out.error = "a '{' without its '}'";
      return out;
    }
    std::string_view ref = text.substr(open + 1, close - open - 1);
    const std::size_t colon = ref.find(':');
    WordingPiece piece{std::string(ref.substr(0, colon)), "", true};
    if (colon != std::string_view::npos) piece.form = std::string(ref.substr(colon + 1));
    if (piece.text.empty()) {
      out.error = "an empty slot name in '{}'";
      return out;
    }
    out.pieces.push_back(std::move(piece));
    i = close + 1;
  }
  if (text.find('}') != std::string_view::npos && out.error.empty()) {
    std::size_t depth = 0;
    for (char c : text) {
      if (c == '{') ++depth;
      if (c == '}' && depth-- == 0) {
        out.error = "a '}' without its '{'";
        break;
      }
    }
  }
  return out;
}

}  // namespace construe::outcome
