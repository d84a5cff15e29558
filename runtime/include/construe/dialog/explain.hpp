// Text views of a dialog for people: the last turn's analysis (`:why`) and the world as a
// table (`:world`). The HTML transcript reuses the pieces.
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
// One row per object: name, type, colour, size, x, y, heading (its compass point in the
// words of `replies`), under the headings of the reply file's `chat columns`.
std::string world_table(const std::vector<world::ObjectInfo>& objects,
                        const reply::Replies& replies);
// One of the chat's own texts in the words of `replies` (the reply file's `chat KEY`,
// docs/replies.md): `\n` starts a line, each `{name}` of `fields` is filled in. The key
// itself when the file has none (a table without a reply file).
using TextFields = std::vector<std::pair<std::string_view, std::string>>;
std::string chat_text(const reply::Replies& replies, std::string_view key,
                      const TextFields& fields = {});
// The scene legend's texts (SceneText::legend) in the words of `replies`.
std::vector<std::string> scene_legend(const reply::Replies& replies);
// The pictures' axis labels and the compass's north (SceneText::axes) in the reply file's words.
std::vector<std::string> scene_axes(const reply::Replies& replies);
// JSON text that never throws: bytes that are not UTF-8 (a user can type anything) become
// U+FFFD.
std::string json_text(const nlohmann::json& j, int indent = -1);
// A heading as degrees and the nearest compass point, e.g. "63° (northeast)": the point is
// the reply file's `heading` entry for its angle (0, 45, ... 315, counter-clockwise from
// east); just the degrees when the file has none.
std::string heading_text(double yaw, const reply::Replies& replies);

}  // namespace construe::dialog
