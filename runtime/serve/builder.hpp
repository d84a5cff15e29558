// Compiling a served grammar with the `ecgc` program (the runtime never links the
// compiler): `ecgc lint --format json` for the diagnostics, then `ecgc build` for the table.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace construe::serve {

struct BuildOutcome {
  bool ok = false;                                       // a table was written
  std::string table;                                     // its path when ok
  nlohmann::json diagnostics = nlohmann::json::array();  // ecgc's JSON diagnostics
  std::size_t errors = 0, warnings = 0;
  std::string message;  // one line for people: what was built, or why nothing was
  double milliseconds = 0;
};

// Lints `prefs` and, when it has no errors, builds it into `out`.
BuildOutcome build_grammar(const std::filesystem::path& ecgc, const std::filesystem::path& prefs,
                           const std::filesystem::path& out);

}  // namespace construe::serve
