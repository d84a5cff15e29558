// Diagnostics: errors and warnings with a stable check id and a source span.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "ecgc/checks.hpp"
#include "ecgc/source.hpp"

namespace ecgc {

struct Note {
  Span span;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  CheckId check{};  // its name, check_name(check), is the stable id, e.g. "undefined-type"
  Span span;
  std::string message;
  std::vector<Note> notes;
};

// Collects diagnostics; severities come from the check catalogue (checks.hpp).
class Diagnostics {
 public:
  // Reports `check` at `span` with the catalogue's severity for that check.
  Diagnostic& report(CheckRef check, Span span, std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  bool has_errors() const;
  std::size_t error_count() const;
  std::size_t warning_count() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  std::vector<Diagnostic>& items() { return items_; }
  // Sorts by file path, line, column, then check id; drops exact duplicates.
  void sort_and_dedupe(const SourceManager& sources);

 private:
  std::vector<Diagnostic> items_;
};

// `path:line:col: error: message [check]`, then the offending line and a caret line.
void print_text(std::ostream& out, const Diagnostics& diags, const SourceManager& sources);
// One JSON array of objects {file, line, column, end_line, end_column, severity, check,
// message, notes}.
void print_json(std::ostream& out, const Diagnostics& diags, const SourceManager& sources);

}  // namespace ecgc
