// "Did you mean": the one rule for suggesting a name in place of a misspelt one, used by the
// resolver's messages and by the editor's quick fixes, so that both propose the same name.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace ecgc {

// Levenshtein distance (insertions, deletions, substitutions of bytes).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The nearest of `names` to `wrong` that is close enough to be a misspelling of it: at most a
// third of its length in edits, and at least two are allowed. "" when none is (or when only
// `wrong` itself is). The first of equally near names wins.
std::string nearest_name(std::string_view wrong, std::span<const std::string_view> names);
std::string nearest_name(std::string_view wrong, std::span<const std::string> names);

}  // namespace ecgc
