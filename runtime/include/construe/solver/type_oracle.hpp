// How the solver asks the ontology whether one type is a subtype of another. The solver
// does not read the grammar's ontology itself: whoever has it (the table, a test) passes a
// function in. The default knows only equality and the top types.
#pragma once

#include <array>
#include <functional>
#include <string_view>

namespace construe::solver {

// isa(sub, super): is every `sub` a `super`? Must be reflexive.
using TypeOracle = std::function<bool(std::string_view sub, std::string_view super)>;

// The type names every object belongs to when no ontology says otherwise.
inline constexpr std::array<std::string_view, 3> kTopTypes{"object", "entity", "thing"};

// Exact match, or `super` is one of kTopTypes.
bool default_isa(std::string_view sub, std::string_view super);

}  // namespace construe::solver
