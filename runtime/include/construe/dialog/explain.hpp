// Text views of a dialog for people: the last turn's analysis (`:why`) and the chat's own
// texts from the reply file. The HTML transcript reuses the pieces.
#pragma once

#include <string>
#include <vector>

#include "construe/dialog/session.hpp"

namespace construe::dialog {

// The construction tree of the best analysis: one line per construction with its role in
// the parent, its token span [begin, end) and its words, indented by depth; its notes (an
// unknown word, constituents left out) in the words of `words`.
std::string tree_text(const Table& table, const AnalysisResult& r, const reply::Replies& words);
// The SemSpec's meaning as an indented tree from the root: schema instances and the role
// fillers that say something (a string, or a type more specific than the role declares);
// constructions are left out (they are the form, shown by the tree).
std::string semspec_text(const SemSpec& s);
// What `:why` prints: the tree, the SemSpec and the n-tuple, or why there is no analysis.
std::string why_text(const Table& table, const Turn& turn);
// One of the chat's own texts in the words of `replies` (the reply file's `chat KEY`,
// docs/replies.md): `\n` starts a line, each `{name}` of `fields` is filled in. The key
// itself when the file has none (a table without a reply file).
using TextFields = std::vector<std::pair<std::string_view, std::string>>;
std::string chat_text(const reply::Replies& replies, std::string_view key,
                      const TextFields& fields = {});
// JSON text that never throws: bytes that are not UTF-8 (a user can type anything) become
// U+FFFD.
std::string json_text(const nlohmann::json& j, int indent = -1);

}  // namespace construe::dialog
