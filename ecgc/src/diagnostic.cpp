#include "ecgc/diagnostic.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <tuple>

#include "ecgc/checks.hpp"

namespace ecgc {

Diagnostic& Diagnostics::report(CheckRef check, Span span, std::string message) {
  Diagnostic d;
  d.check = check.check();
  d.severity = check_info(d.check).severity;
  d.span = span;
  d.message = std::move(message);
  items_.push_back(std::move(d));
  return items_.back();
}

bool Diagnostics::has_errors() const {
  return error_count() > 0;
}

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(
      std::count_if(items_.begin(), items_.end(),
                    [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

std::size_t Diagnostics::warning_count() const {
  return items_.size() - error_count();
}

void Diagnostics::sort_and_dedupe(const SourceManager& sources) {
  // Keys computed once: a line and column cost a scan of the line, and a comparison sort
  // asks for each key many times (slow with many diagnostics on one very long line).
  // CheckId order is the order of the ids (the catalogue is sorted).
  using Key = std::tuple<std::string_view, std::uint32_t, std::uint32_t, CheckId, std::string_view>;
  std::vector<Key> keys;
  keys.reserve(items_.size());
  for (const Diagnostic& d : items_) {
    LineCol lc = sources.line_col(d.span);
    keys.emplace_back(sources.path(d.span.file), lc.line, lc.column, d.check, d.message);
  }
  std::vector<std::size_t> order(items_.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  // Decide before moving anything: the keys view the diagnostics' strings.
  std::vector<bool> duplicate(order.size(), false);
  for (std::size_t k = 1; k < order.size(); ++k)
    duplicate[k] = keys[order[k]] == keys[order[k - 1]];
  std::vector<Diagnostic> sorted;
  sorted.reserve(items_.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (!duplicate[k]) sorted.push_back(std::move(items_[order[k]]));
  }
  items_ = std::move(sorted);
}

namespace {

std::string_view severity_name(Severity s) {
  return s == Severity::Error ? "error" : "warning";
}

// Reproduces the leading whitespace of `line` up to `column` so that tabs line up.
std::string caret_line(std::string_view line, std::uint32_t column, std::uint32_t width) {
  std::string out;
  std::uint32_t col = 1;
  for (std::size_t i = 0; i < line.size() && col < column; ++i) {
    auto c = static_cast<unsigned char>(line[i]);
    if ((c & 0xC0u) == 0x80u) continue;
    out.push_back(c == '\t' ? '\t' : ' ');
    ++col;
  }
  out.push_back('^');
  for (std::uint32_t i = 1; i < width; ++i)
    out.push_back('~');
  return out;
}

// Width of the span on its first line, in code points (at least 1).
std::uint32_t span_width(const SourceManager& sources, const Span& span) {
  LineCol a = sources.line_col(span.file, span.begin);
  LineCol b = sources.line_col(span.file, span.end);
  if (b.line != a.line || b.column <= a.column) return 1;
  return std::min<std::uint32_t>(b.column - a.column, 200);
}

void print_location(std::ostream& out, const SourceManager& sources, const Span& span) {
  LineCol lc = sources.line_col(span);
  out << sources.path(span.file) << ':' << lc.line << ':' << lc.column << ": ";
}

void print_excerpt(std::ostream& out, const SourceManager& sources, const Span& span) {
  if (!span.file.valid()) return;
  LineCol lc = sources.line_col(span);
  std::string_view line = sources.line_text(span.file, lc.line);
  if (line.size() > 300) return;  // a pathological line: the location is enough
  out << "  " << line << '\n'
      << "  " << caret_line(line, lc.column, span_width(sources, span)) << '\n';
}

}  // namespace

void print_text(std::ostream& out, const Diagnostics& diags, const SourceManager& sources) {
  for (const Diagnostic& d : diags.items()) {
    print_location(out, sources, d.span);
    out << severity_name(d.severity) << ": " << d.message << " [" << check_name(d.check) << "]\n";
    print_excerpt(out, sources, d.span);
    for (const Note& n : d.notes) {
      if (n.span.file.valid()) print_location(out, sources, n.span);
      out << "note: " << n.message << '\n';
      print_excerpt(out, sources, n.span);
    }
  }
}

void print_json(std::ostream& out, const Diagnostics& diags, const SourceManager& sources) {
  auto location = [&](const Span& span) {
    LineCol a = sources.line_col(span.file, span.begin);
    LineCol b = sources.line_col(span.file, span.end);
    return nlohmann::json{{"file", sources.path(span.file)},
                          {"line", a.line},
                          {"column", a.column},
                          {"end_line", b.line},
                          {"end_column", b.column}};
  };
  nlohmann::json all = nlohmann::json::array();
  for (const Diagnostic& d : diags.items()) {
    nlohmann::json j = location(d.span);
    j["severity"] = severity_name(d.severity);
    j["check"] = check_name(d.check);
    j["message"] = d.message;
    nlohmann::json notes = nlohmann::json::array();
    for (const Note& n : d.notes) {
      nlohmann::json nj = n.span.file.valid() ? location(n.span) : nlohmann::json::object();
      nj["message"] = n.message;
      notes.push_back(std::move(nj));
    }
    j["notes"] = std::move(notes);
    all.push_back(std::move(j));
  }
  out << all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace ecgc
