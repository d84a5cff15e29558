// Compares a loaded table with the grammar it was built from: every construction, schema,
// ontology type, token and word form the front end resolved must be found, equal, through
// the runtime's table accessors. Used by `ecgc build --verify` and the round-trip tests.
// This is the one place where the compiler links the runtime.
#pragma once

#include <string>
#include <vector>

#include "construe/table/table.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

// The differences found, one message each; empty when the table matches.
std::vector<std::string> compare_with_table(const Grammar& grammar, const Project& project,
                                            const construe::Table& table);

}  // namespace ecgc
