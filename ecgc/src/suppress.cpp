#include "ecgc/suppress.hpp"

#include <algorithm>

namespace ecgc {
namespace {

bool is_id_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
}

bool blank(std::string_view s) {
  return s.find_first_not_of(" \t") == std::string_view::npos;
}

// Whether the suppression comment stands alone on its line (it then covers the next line).
bool comment_only(std::string_view line) {
  std::size_t at = ignore_marker_at(line);
  std::size_t comment = std::min(line.rfind("//", at), line.rfind('#', at));
  return at != std::string_view::npos && blank(line.substr(0, comment));
}

bool names(std::string_view line, CheckId check) {
  std::vector<CheckId> ids = ignored_check_ids(line);
  return std::find(ids.begin(), ids.end(), check) != ids.end();
}

}  // namespace

std::size_t ignore_marker_at(std::string_view line) {
  std::size_t at = line.find(kIgnoreMarker);
  if (at == std::string_view::npos) return at;
  std::size_t slashes = line.rfind("//", at);
  std::size_t hash = line.rfind('#', at);
  return slashes != std::string_view::npos || hash != std::string_view::npos
             ? at
             : std::string_view::npos;
}

std::vector<std::string> ignored_checks(std::string_view line) {
  std::vector<std::string> ids;
  std::size_t at = ignore_marker_at(line);
  if (at == std::string_view::npos) return ids;
  std::size_t i = at + kIgnoreMarker.size();
  while (i < line.size()) {
    char c = line[i];
    if (c == ' ' || c == '\t' || c == ',' || c == ':') {
      ++i;
      continue;
    }
    if (!is_id_char(c)) break;
    std::size_t start = i;
    while (i < line.size() && is_id_char(line[i]))
      ++i;
    ids.emplace_back(line.substr(start, i - start));
  }
  return ids;
}

std::vector<CheckId> ignored_check_ids(std::string_view line) {
  std::vector<CheckId> out;
  for (const std::string& id : ignored_checks(line)) {
    if (std::optional<CheckId> c = find_check_id(id)) out.push_back(*c);
  }
  return out;
}

void apply_suppressions(Diagnostics& diags, const SourceManager& sources) {
  auto silenced = [&](const Diagnostic& d) {
    if (!d.span.file.valid()) return false;
    std::uint32_t line = sources.line_col(d.span).line;
    if (names(sources.line_text(d.span.file, line), d.check)) return true;
    if (line < 2) return false;
    std::string_view above = sources.line_text(d.span.file, line - 1);
    return comment_only(above) && names(above, d.check);
  };
  auto& items = diags.items();
  items.erase(std::remove_if(items.begin(), items.end(), silenced), items.end());
}

}  // namespace ecgc
