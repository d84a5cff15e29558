// The n-tuple (docs/ntuple.md) as typed values. parse_request() checks the JSON against
// the contract field by field; each piece remembers its JSON pointer so that a
// clarification can name the descriptor it is about.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "construe/world/geometry.hpp"
#include "construe/world/result.hpp"

namespace construe::solver {

enum class Givenness { definite, indefinite, wh, unspecified };
enum class Number { singular, plural };
enum class SizeWord { big, small };
enum class Degree { positive, comparative, superlative };
enum class Heading { north, south, east, west };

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
  west_of
};

struct LocationDescriptor;

struct ObjectDescriptor {
  std::string pointer;  // JSON pointer of this descriptor in the n-tuple
  std::string type;
  Givenness givenness = Givenness::unspecified;
  Number number = Number::singular;
  std::optional<std::string> referent;
  std::optional<std::string> color;
  std::optional<SizeWord> size;
  Degree degree = Degree::positive;
  // Shared and immutable: the type is recursive (a location names other objects).
  std::shared_ptr<const LocationDescriptor> location;
  bool pronoun = false;
  bool anaphoric_one = false;
};

struct LocationDescriptor {
  std::string pointer;
  Relation relation = Relation::at;
  std::optional<world::Vec2> point;         // relation "location"
  std::vector<ObjectDescriptor> landmarks;  // object, then second_object (between)
};

enum class ProcessKind { motion, caused_motion, serial, conditional, stop };

struct Predication;

struct Process {
  std::string pointer;
  ProcessKind kind = ProcessKind::motion;
  std::string action;
  std::optional<ObjectDescriptor> protagonist;
  // What is moved: one descriptor, or each member of a group ("box1 and box2").
  std::vector<ObjectDescriptor> acted_upon;
  std::optional<Heading> heading;
  std::optional<double> distance;  // metres
  double speed = 0.5;              // 0..1
  std::optional<LocationDescriptor> goal;
  std::vector<Process> steps;  // serial
  // conditional: run `consequence` if `condition` holds (shared and immutable, as the
  // types are recursive)
  std::shared_ptr<const Predication> condition;
  std::shared_ptr<const Process> consequence;
};

struct Property {
  std::string name;  // color, size
  std::string value;
  Degree degree = Degree::positive;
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
};

enum class Wh { where, which, what, how_many };

struct Query {
  std::optional<Wh> wh;  // none: a yes/no question
  std::optional<std::string> asked_property;
  Predication predication;
};

enum class PredicateType { command, query, assertion, conditional, fragment, not_understood };

struct Request {
  PredicateType type = PredicateType::command;
  std::string return_type;
  std::string utterance;
  std::vector<ObjectDescriptor> addressees;  // empty: the default robot
  std::optional<Process> process;
  std::optional<Predication> condition;
  std::optional<Predication> assertion;
  std::optional<Query> query;
  std::optional<ObjectDescriptor> fragment;
  std::vector<std::string> missing;
};

// What is wrong with an n-tuple, and where.
struct NtupleError {
  std::string pointer;
  std::string message;
};

template <class T>
using Parsed = world::Result<T, NtupleError>;

Parsed<Request> parse_request(const nlohmann::json& ntuple);
Parsed<ObjectDescriptor> parse_object(const nlohmann::json& j, const std::string& pointer);

std::string_view to_string(Heading h);
std::string_view to_string(Relation r);
world::Vec2 unit_vector(Heading h);
double yaw_of(Heading h);

}  // namespace construe::solver
