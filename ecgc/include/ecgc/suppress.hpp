// Suppression comments: `ecgc-ignore: check-id[, check-id...]` in a comment (`//` in grammar
// and ontology files, `#` in token, word-form and inflection files) silences those checks on
// its own line, and, when the comment stands alone on its line, on the next line too.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ecgc/diagnostic.hpp"

namespace ecgc {

inline constexpr std::string_view kIgnoreMarker = "ecgc-ignore";

// Where the marker starts inside a comment on `line`, or npos.
std::size_t ignore_marker_at(std::string_view line);

// The check ids a line's suppression comment names, as written (none without one).
std::vector<std::string> ignored_checks(std::string_view line);
// The checks a line's suppression comment names; ids the catalogue lacks are left out.
std::vector<CheckId> ignored_check_ids(std::string_view line);

// Drops the diagnostics a suppression comment silences.
void apply_suppressions(Diagnostics& diags, const SourceManager& sources);

}  // namespace ecgc
