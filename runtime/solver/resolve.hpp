// Resolving object descriptors against the world: which objects a description fits, and
// what givenness makes of that (the one meant, one at random, all, or a question back).
#pragma once

#include <random>
#include <string>
#include <variant>
#include <vector>

#include "construe/solver/type_oracle.hpp"
#include "construe/world/world.hpp"
#include "ntuple.hpp"

namespace construe::solver {

// What descriptors are resolved against: the objects as they are now.
struct Scene {
  std::vector<world::ObjectInfo> objects;
  world::Room room;
  world::Vec2 viewer;  // the robot's position (behind, in front of, left, right)
  TypeOracle isa = default_isa;
};

// Indices into Scene::objects.
struct Matches {
  std::vector<std::size_t> objects;
};
// A definite singular description fits several objects: ask which.
struct Ambiguous {
  std::string pointer;  // of the descriptor
  std::vector<std::string> candidates;
  std::string words;  // "red box"
};
// Nothing fits.
struct Unknown {
  std::string words;  // "small green box"
};

using Found = std::variant<Matches, Ambiguous, Unknown>;

// Every object the description fits (its landmarks resolved by their own givenness).
Found find_matches(const ObjectDescriptor& d, const Scene& scene, std::mt19937_64& rng);
// The objects meant: definite singular -> exactly one (else Ambiguous), indefinite
// singular -> one picked with `rng`, plural or wh -> all; none fits -> Unknown.
Found resolve(const ObjectDescriptor& d, const Scene& scene, std::mt19937_64& rng);

// The objects of `scene` whose type is a `type` (the comparison class of big/small).
std::vector<world::ObjectInfo> objects_of_type(const Scene& scene, std::string_view type);

// Case-insensitive equality of names and colours.
bool same_word(std::string_view a, std::string_view b);

}  // namespace construe::solver
