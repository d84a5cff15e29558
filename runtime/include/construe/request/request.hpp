// The request: the n-tuple (docs/ntuple.md) as a typed, versioned value. It is what crosses
// the stages after the language front end: the dialog turns the specializer's JSON into it
// once (from_json), and the solver, the dialog and the corpus tools read it; to_json gives
// its JSON form back. docs/ntuple.schema.json is the contract of that form (a test checks
// that the schema's enumerations and the names below agree).
//
// Category names, colours, actions and units are the grammar's words (ontology types and
// template values), so they stay strings; what the engine itself decides on (headings,
// relations, process kinds, return types, ...) is an enum.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "construe/result.hpp"

namespace construe::request {

// The version of the request's form. It goes up when a field is added, removed or changes
// meaning; docs/ntuple.md lists the versions. Each version so far only adds to the one
// before, so an n-tuple of an earlier version (from kOldestVersion) reads as it was meant.
inline constexpr std::uint32_t kVersion = 3;
inline constexpr std::uint32_t kOldestVersion = 1;

enum class PredicateType { command, query, assertion, conditional, fragment, not_understood };
enum class ReturnType {
  error_descriptor,
  boolean,
  location,
  object_list,
  count,
  property,
  distance,
  none
};
enum class Givenness { definite, indefinite, wh, unspecified };
enum class Number { singular, plural };
enum class SizeWord { big, small };
enum class Degree { positive, comparative, superlative };
enum class Heading { north, south, east, west };
enum class ControlState { ongoing, ended };
enum class ProcessKind { motion, caused_motion, serial, conditional, stop, refrain, turn };
// A turn to a side of the way the robot faces: a quarter turn left or right, or a half turn.
enum class Rotation { left, right, around };
enum class Wh { where, which, what, how_many, how_far };
// What a robot carried out last ("what did you do?") or carries out now ("what are you doing?").
enum class Activity { completed, ongoing };
// The qualifiers of an object descriptor, by their names in the JSON form: what an anaphoric
// "one" may take over from its antecedent (the templates' `one_takes`), and what a
// predication may say of its protagonist.
enum class Qualifier { color, size, location, degree, features };
// Why the specializer made no request of an analysis (a not_understood n-tuple's `reason`):
// it had no SemSpec, nothing at the templates' root, no template fitted, or a template fitted
// but a required field found nothing. The reply file words each (outcome kinds no_meaning,
// no_template, required_field); `missing` says the same for developers.
enum class Unmatched { no_analysis, no_meaning, no_template, required_field };

enum class Relation {
  at,
  location,
  near,
  next_to,
  behind,
  in_front_of,
  left_of,
  right_of,
  between,
  north_side,
  south_side,
  east_side,
  west_side,
  north_of,
  south_of,
  east_of,
  west_of,
  start_point,     // where the robot started ("return to your starting point")
  previous_place,  // where the robot was before its last move ("go back", "vuelve")
  // Of the objects a description fits, those whose footprints are nearest to (farthest
  // from) the landmark: "the box closest to box1", "which box is farthest from you?"
  closest_to,
  farthest_from,
  // The landmark a distance is measured from ("how far is box1 from box2?"), or a goal a
  // metre further from it ("push the green box away from box1").
  away_from,
  // A card game's places: onto a card or a pile ("put it on the foundation"), the top of a
  // pile ("is the seven on top of a column?"), and within one ("the one in the second
  // column", "move it to the third column").
  on,
  on_top_of,
  in
};

// A point of the floor plan, in metres (relation "location").
struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

struct LocationDescriptor;

struct ObjectDescriptor {
  std::string pointer;  // JSON pointer of this descriptor in the n-tuple
  // Empty only in the specializer's n-tuple (read_specialized), before the discourse gives
  // a descriptor that names no category (a pronoun, "the small one") the task's general type.
  std::string type;
  Givenness givenness = Givenness::unspecified;
  Number number = Number::singular;
  std::optional<std::string> referent;
  std::optional<std::string> color;
  std::optional<SizeWord> size;
  // The task's own qualifiers, by the names its templates give them ("rank", "suit",
  // "position", "state"): "the five of hearts" is {rank: five, suit: hearts}. The values are
  // the grammar's words, as a colour is.
  std::map<std::string, std::string> features;
  Degree degree = Degree::positive;
  // Shared and immutable: the type is recursive (a location names other objects).
  std::shared_ptr<const LocationDescriptor> location;
  // The kind of pronoun ("personal") when the descriptor is one.
  std::optional<std::string> pronoun;
  bool anaphoric_one = false;
  // The robot spoken to ("you", "tú", "usted"): the addressee, else the default robot.
  bool hearer = false;
  // What the discourse reads and the n-tuple's JSON form never shows (the specializer's
  // internal fields `_gender` and `_accepts`, docs/templates.md): the grammatical gender a
  // pronoun's antecedent must share, and the ontology type ("@movable") its slot accepts.
  std::optional<std::string> gender;
  std::optional<std::string> accepts;
  // Which of the fields with a default the n-tuple states: to_json writes them back, and a
  // clarification answer overrides only what it says.
  struct Stated {
    bool givenness = false;
    bool number = false;
    bool degree = false;
  } stated;
};

struct LocationDescriptor {
  std::string pointer;
  Relation relation = Relation::at;
  std::optional<Point> point;               // relation "location"
  std::vector<ObjectDescriptor> landmarks;  // object, then second_object (between)
};

// A distance as said: a number of units (a unit is the grammar's word, "meter", "inch").
struct Distance {
  double value = 0.0;
  std::string units;
  double metres = 0.0;  // the same distance in metres
};

struct Predication;

struct Process {
  std::string pointer;
  ProcessKind kind = ProcessKind::motion;
  std::string action;  // the grammar's action word ("push", "go"); empty when none is said
  std::optional<ObjectDescriptor> protagonist;
  // What is moved: one descriptor, or each member of a group ("box1 and box2").
  std::vector<ObjectDescriptor> acted_upon;
  bool acted_upon_group = false;  // written as a list
  std::optional<Heading> heading;
  std::optional<Distance> distance;
  std::optional<double> speed;  // 0..1; none: the default speed
  std::optional<LocationDescriptor> goal;
  // turn: to `heading`, by `rotation`, or to face `facing` (one of the three)
  std::optional<Rotation> rotation;
  std::optional<ObjectDescriptor> facing;
  std::optional<ControlState> control_state;
  std::vector<Process> steps;  // serial
  // conditional: run `consequence` if `condition` holds (shared and immutable, as the
  // types are recursive)
  std::shared_ptr<const Predication> condition;
  std::shared_ptr<const Process> consequence;
  // refrain: the process not to carry out ("do not push the red box"; JSON "process")
  std::shared_ptr<const Process> refrained;
};

struct Property {
  // color, size, or a feature's name ("suit", "state"): the task's templates name it, and
  // the application refuses what it has no such property for.
  std::string name;
  std::string value;
  std::optional<Degree> degree;
};

struct Comparison {
  bool more = true;  // bigger (more) or smaller (less)
  ObjectDescriptor object;
};

struct Predication {
  std::string pointer;
  ObjectDescriptor protagonist;
  std::optional<Property> property;
  std::optional<LocationDescriptor> relation;
  std::optional<Comparison> comparison;
  std::optional<ObjectDescriptor> category;
  bool negated = false;              // denied: "the box is not red"
  std::optional<Activity> activity;  // asks what the protagonist did or does
};

struct Query {
  std::optional<Wh> wh;  // none: a yes/no question
  std::optional<std::string> asked_property;
  Predication predication;
};

struct Request {
  std::uint32_t version = kVersion;
  PredicateType type = PredicateType::command;
  ReturnType return_type = ReturnType::none;
  std::string utterance;
  std::vector<ObjectDescriptor> addressees;  // empty: the default addressee
  bool addressee_group = false;              // written as a list
  std::optional<Process> process;
  std::optional<Predication> condition;
  std::optional<Predication> assertion;
  std::optional<Query> query;
  std::optional<ObjectDescriptor> fragment;
  std::vector<std::string> missing;
  std::optional<Unmatched> reason;  // not_understood by the specializer
};

// A unit of distance the grammar names ("meter") and its length. The task's units come
// from its templates (map `units`, docs/templates.md), not from code.
struct Unit {
  std::string name;
  double metres = 0.0;
};
using Units = std::vector<Unit>;

// What is wrong with an n-tuple, and where (a JSON pointer).
struct Error {
  std::string pointer;
  std::string message;
};

template <class T>
using Parsed = construe::Result<T, Error>;

// The n-tuple's JSON checked against the contract field by field; the first fault found,
// with its JSON pointer, when it does not hold.
// A distance is in one of `units` (none: no distance is readable).
Parsed<Request> from_json(const nlohmann::json& ntuple, const Units& units = {});
// One object descriptor found at `pointer` of an n-tuple (a clarification's descriptor).
Parsed<ObjectDescriptor> object_from_json(const nlohmann::json& j, const std::string& pointer);
// The specializer's n-tuple, before the discourse: as from_json, except that a descriptor
// may name no category yet (its `type` is then empty) and that fields whose names start
// with '_' are internal: `_gender` and `_accepts` of a descriptor are read into `gender`
// and `accepts`, any other is passed over.
Parsed<Request> read_specialized(const nlohmann::json& ntuple, const Units& units = {});

// The JSON form: from_json(to_json(r)) gives r back, and to_json(from_json(j)) is j with
// "version" added (and a comparison's property and direction spelt out). A descriptor's
// givenness, number and degree are written when stated or not at their default; its
// internal fields (gender, accepts) never, nor an empty type.
nlohmann::json to_json(const Request& r);
nlohmann::json to_json(const ObjectDescriptor& d);
nlohmann::json to_json(const LocationDescriptor& l);

// Each enum's names in the JSON form, in the enum's order.
template <class E>
struct Named {
  std::string_view name;
  E value;
};
template <class E>
std::span<const Named<E>> names();

// The name of an enum value in the JSON form.
template <class E>
std::string_view name(E value) {
  for (const Named<E>& n : names<E>()) {
    if (n.value == value) return n.name;
  }
  return "?";
}

// The enum value of a name, or none.
template <class E>
std::optional<E> parse_name(std::string_view text) {
  for (const Named<E>& n : names<E>()) {
    if (n.name == text) return n.value;
  }
  return std::nullopt;
}

}  // namespace construe::request
