// The table's Replies section as lookups (validated by the loader: every index is in range).
#include "construe/reply/reply.hpp"

namespace construe::reply {

namespace {

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  while (!s.empty()) {
    const std::size_t at = s.find(sep);
    if (at != 0) out.emplace_back(s.substr(0, at));
    if (at == std::string_view::npos) break;
    s.remove_prefix(at + 1);
  }
  return out;
}

}  // namespace

bool Replies::empty() const {
  for (const Choices& c : wordings) {
    if (!c.empty()) return false;
  }
  return true;
}

Replies load_replies(const Table& table) {
  Replies r;
  for (const format::ReplyRecord& rec : table.replies()) {
    Variant v{split(table.str(rec.features), ','), std::string(table.str(rec.text)), {}};
    const std::string_view cls = outcome::kEntryClasses[rec.entry_class];
    if (cls == "say") {
      v.pieces = outcome::parse_wording(v.text).pieces;
      r.wordings[rec.key].push_back(std::move(v));
      continue;
    }
    const std::string key(table.str(rec.key));
    if (cls == "gender") r.genders[key] = v.text;
    if (cls == "setting" && key == "order") r.order = split(v.text, ' ');
    r.words[rec.entry_class][key].push_back(std::move(v));
  }
  return r;
}

}  // namespace construe::reply
