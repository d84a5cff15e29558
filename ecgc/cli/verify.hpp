#pragma once

#include <string>

#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"

namespace ecgc::cli {

// Reloads the table at `path` through the runtime loader and compares it with the grammar;
// prints what differs. True when the table matches.
bool verify_table(const std::string& path, const Grammar& grammar, const Project& project);

}  // namespace ecgc::cli
