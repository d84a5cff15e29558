// `.tokens` files (ecg-language.md section 6): one entry per line,
// `lemma :: Parent :: chain <-- value [:: chain <-- value ...]`, `#` lines and blank lines
// skipped. Whether the parent exists and declares the chain is checked by the resolver; here
// every line is checked for its form, and a malformed line is reported and left out.
#include <string>
#include <vector>

#include "ecgc/parse.hpp"
#include "parse_text_files.hpp"

namespace ecgc {
namespace {

using text_files::FileReporter;
using text_files::in_quotes;

class TokenReader {
 public:
  explicit TokenReader(FileReporter& out) : out_(out) {}

  void read_line(std::string_view raw, std::vector<ast::TokenEntry>& entries) {
    std::string_view line = text_files::trim(raw);
    if (line.empty() || line.front() == '#') return;
    if (!out_.check_utf8(line)) return;
    ast::TokenEntry entry;
    if (read_entry(line, entry)) entries.push_back(std::move(entry));
  }

 private:
  bool read_entry(std::string_view line, ast::TokenEntry& entry) {
    text_files::split_trimmed(line, "::", fields_);
    if (fields_.size() < 3) {
      out_.report("token-bad-format", line,
                  "a token entry needs at least three '::'-separated fields: "
                  "lemma :: Parent :: chain <-- value");
      return false;
    }
    entry.span = out_.span(line);
    return read_lemma(fields_[0], line, entry) && read_parent(fields_[1], entry) &&
           read_constraints(entry);
  }

  bool read_lemma(std::string_view field, std::string_view line, ast::TokenEntry& entry) {
    if (field.empty()) {
      out_.report("token-bad-format", out_.span(line.substr(0, 0)), "the lemma is missing");
      return false;
    }
    for (char c : field) {
      if (text_files::is_trim_blank(c)) {
        out_.report("token-bad-format", field,
                    "the lemma " + in_quotes(field) +
                        " contains blanks; word forms never do, so no word can reach this "
                        "token (write multi-word lemmas with '_')");
        return false;
      }
    }
    entry.lemma = ast::Name{std::string(field), out_.span(field)};
    return true;
  }

  bool read_parent(std::string_view field, ast::TokenEntry& entry) {
    if (field.empty()) {
      out_.report("token-bad-format", field, "the parent construction (second field) is missing");
      return false;
    }
    if (!is_identifier(field)) {
      out_.report("token-bad-format", field,
                  "the parent " + in_quotes(field) + " is not a construction name");
      return false;
    }
    entry.parent = ast::Name{std::string(field), out_.span(field)};
    return true;
  }

  // Stops at the first bad constraint: the entry is dropped anyway, one report is enough.
  bool read_constraints(ast::TokenEntry& entry) {
    for (std::size_t i = 2; i < fields_.size(); ++i) {
      ast::TokenConstraint c;
      if (!read_constraint(fields_[i], c)) return false;
      entry.constraints.push_back(std::move(c));
    }
    return true;
  }

  // `chain <-- value`, exactly one `<--`.
  bool read_constraint(std::string_view field, ast::TokenConstraint& c) {
    if (field.empty()) {
      out_.report("token-bad-format", field,
                  "an empty constraint field (two '::' in a row, or '::' at the end)");
      return false;
    }
    std::size_t arrow = field.find("<--");
    if (arrow == std::string_view::npos) {
      out_.report("token-bad-format", field,
                  "the constraint " + in_quotes(field) + " is not of the form chain <-- value");
      return false;
    }
    if (field.find("<--", arrow + 3) != std::string_view::npos) {
      out_.report("token-bad-format", field,
                  "the constraint " + in_quotes(field) + " holds more than one '<--'");
      return false;
    }
    std::string_view chain = text_files::trim(field.substr(0, arrow));
    std::string_view value = text_files::trim(field.substr(arrow + 3));
    if (!value.empty() && value.front() == '>') {
      out_.report("token-bad-format", field,
                  "tokens can only assign with '<--'; '<-->' is not allowed here");
      return false;
    }
    if (!text_files::read_chain(chain, out_, c.chain)) {
      out_.report("token-bad-format", chain.empty() ? field : chain,
                  chain.empty() ? std::string("the slot chain before '<--' is missing")
                                : "the left side " + in_quotes(chain) + " is not a slot chain");
      return false;
    }
    if (value.empty()) {
      out_.report("token-bad-format", field, "the value after '<--' is missing");
      return false;
    }
    auto problem = text_files::read_value(value, out_, c.value);
    if (problem != text_files::ValueProblem::None) {
      out_.report("token-bad-format", value, text_files::value_problem_text(problem, value));
      return false;
    }
    c.span = out_.span(field);
    return true;
  }

  FileReporter& out_;
  std::vector<std::string_view> fields_;  // reused from line to line
};

}  // namespace

ast::TokenFile parse_tokens(FileId file, const SourceManager& sources, Diagnostics& diags) {
  ast::TokenFile result;
  result.file = file;
  FileReporter out(file, sources.text(file), diags);
  if (!out.check_not_binary()) return result;
  out.check_bom();
  TokenReader reader(out);
  text_files::LineReader lines(out.text());
  text_files::Line line;
  while (lines.next(line))
    reader.read_line(line.text, result.entries);
  return result;
}

}  // namespace ecgc
