// What the solver has to say, without words: an outcome kind (construe/outcome_kinds.hpp)
// and the typed slots it carries. The reply stage (runtime/reply) words it in the language
// of the grammar's reply file; the solver itself builds no text.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "construe/outcome_kinds.hpp"
#include "construe/solver/ntuple.hpp"
#include "construe/world/world.hpp"

namespace construe::solver {

// How a reply refers to an object the solver found.
struct Mention {
  enum class Form { name, pronoun, description };
  Form form = Form::name;
  std::string name;                            // the object's name in the world
  std::string type;                            // its type: the noun a pronoun agrees with
  std::optional<ObjectDescriptor> descriptor;  // form description: the words used for it
};

// By name: "box3".
Mention named(const world::ObjectInfo& o);
// As the descriptor picked it out: a pronoun for a singular pronoun, the description for a
// definite description (made singular), the name otherwise (a name, an indefinite, a
// plural, a wh-word: each object is then named).
Mention mention(const ObjectDescriptor& d, const world::ObjectInfo& o);

struct Phrase {
  outcome::Kind kind = outcome::Kind::internal;
  std::optional<Mention> subject, object, other;
  std::optional<ObjectDescriptor> description, actual_kind;
  std::optional<LocationDescriptor> place;
  std::optional<Heading> heading, side;
  std::optional<double> distance, size, other_size;
  std::optional<world::Vec2> position;
  std::vector<std::string> names, candidates;
  std::optional<std::size_t> count;
  std::string value, actual, detail;
  std::vector<Phrase> parts, because;
};

inline Phrase phrase(outcome::Kind k) {
  Phrase p;
  p.kind = k;
  return p;
}

}  // namespace construe::solver
