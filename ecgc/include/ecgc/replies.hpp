// The reply file reader (docs/replies.md): reads the file the prefs file's REPLY_PATH names,
// checks it against the outcome kinds (construe/outcome_kinds.hpp) and returns its entries
// for the table's Replies section.
#pragma once

#include <vector>

#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

// The checked entries; none when the project has no reply file or the file has errors.
std::vector<ReplyEntry> compile_replies(const Project& project, const Grammar& grammar,
                                        Diagnostics& diags);

}  // namespace ecgc
