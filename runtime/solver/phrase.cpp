#include "construe/solver/phrase.hpp"

namespace construe::solver {

Mention named(const world::ObjectInfo& o) {
  return {Mention::Form::name, o.name, o.type, std::nullopt};
}

Mention mention(const ObjectDescriptor& d, const world::ObjectInfo& o) {
  if (d.pronoun && d.number == Number::singular)  // "them": each by name
    return {Mention::Form::pronoun, o.name, o.type, std::nullopt};
  if (d.referent || d.givenness == Givenness::indefinite || d.number == Number::plural ||
      d.givenness == Givenness::wh) {
    return named(o);
  }
  ObjectDescriptor singular = d;
  singular.number = Number::singular;
  singular.givenness = Givenness::definite;
  return {Mention::Form::description, o.name, o.type, std::move(singular)};
}

}  // namespace construe::solver
