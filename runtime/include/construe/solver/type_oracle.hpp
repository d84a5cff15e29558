// How the solver asks the ontology whether one type is a subtype of another. The solver
// does not read the grammar's ontology itself: whoever has it (the table, a test) passes a
// function in (dialog::make_oracle reads the table's ontology). The default knows only
// equality: which types are general is the ontology's to say, not the solver's.
#pragma once

#include <functional>
#include <string_view>

namespace construe::solver {

// isa(sub, super): is every `sub` a `super`? Must be reflexive.
using TypeOracle = std::function<bool(std::string_view sub, std::string_view super)>;

// The same type name (case aside): a type is itself and nothing else.
bool default_isa(std::string_view sub, std::string_view super);

}  // namespace construe::solver
