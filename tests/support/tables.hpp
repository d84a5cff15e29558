// Building tables in a test: a prefs file through the whole compiler into a loaded Table.
#pragma once

#include <optional>
#include <string>

#include "construe/table/table.hpp"

namespace construe::testing {

// Compiles `prefs` in memory; nothing, with the diagnostics printed, when it has errors.
std::optional<Table> compile_table(const std::string& prefs, std::string* diagnostics = nullptr);

// The ICSI grammars folder, or "" when ../shared is absent (tests then skip).
std::string icsi_dir();

// A prefs file in a temporary folder that includes the ICSI compRobots grammar and adds
// `extra_lines` (TEMPLATE_PATH = ..., say). Returns its path.
std::string comp_robots_prefs_with(const std::string& extra_lines);

}  // namespace construe::testing
