// `.mappings` files (ecg-language.md section 9): `@ontology :: $application$` per non-blank
// line, split at the exact text " :: ". There is no comment syntax: the ICSI analyzer stops
// at any other line, so every such line is an error here.
#include <string>
#include <unordered_map>

#include "ecgc/parse.hpp"
#include "parse_text_files.hpp"

namespace ecgc {
namespace {

using text_files::FileReporter;
using text_files::in_quotes;

std::string without(std::string_view s, char drop) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c != drop) out += c;
  }
  return out;
}

class MappingReader {
 public:
  explicit MappingReader(FileReporter& out) : out_(out) {}

  void read_line(std::string_view raw, std::vector<ast::Mapping>& mappings) {
    std::string_view line = text_files::trim(raw);
    if (line.empty()) return;
    if (!out_.check_utf8(line)) return;
    ast::Mapping m;
    if (!read_mapping(line, m)) return;
    remember(m);
    mappings.push_back(std::move(m));
  }

 private:
  bool read_mapping(std::string_view line, ast::Mapping& m) {
    std::size_t sep = line.find(" :: ");
    if (sep == std::string_view::npos) {
      bool comment = line.starts_with("//") || line.starts_with("#");
      out_.report("mapping-bad-format", line,
                  comment ? "mapping files have no comments; the ICSI analyzer stops at this line"
                          : "a mapping line is '@ontology-type :: $application-name$', with "
                            "exactly one blank on each side of '::'");
      return false;
    }
    if (line.find(" :: ", sep + 4) != std::string_view::npos) {
      out_.report("mapping-bad-format", line, "a mapping line holds more than one ' :: '");
      return false;
    }
    std::string_view left = text_files::trim(line.substr(0, sep));
    std::string_view right = text_files::trim(line.substr(sep + 4));
    m.ontology_name = without(left, '@');
    m.application_name = without(right, '$');
    if (!is_identifier(m.ontology_name)) {
      out_.report("mapping-bad-format", left.empty() ? line : left,
                  "the left side " + in_quotes(left) + " is not an ontology type name");
      return false;
    }
    if (m.application_name.empty()) {
      out_.report("mapping-bad-format", right.empty() ? line : right,
                  "the application name after ' :: ' is empty");
      return false;
    }
    m.span = out_.span(line);
    return true;
  }

  void remember(const ast::Mapping& m) {
    auto [it, inserted] = first_.try_emplace(m.ontology_name, m.span, m.application_name);
    if (inserted) return;
    const std::string& earlier = it->second.second;
    std::string message =
        earlier == m.application_name
            ? "@" + m.ontology_name + " is mapped to " + in_quotes(m.application_name) + " again"
            : "@" + m.ontology_name + " is mapped twice, to " + in_quotes(earlier) + " and to " +
                  in_quotes(m.application_name) + "; clients of the analyzer see only one";
    Diagnostic* d = out_.report("mapping-repeated", m.span, std::move(message));
    if (d) d->notes.push_back(Note{it->second.first, "first mapping of this type"});
  }

  FileReporter& out_;
  // By ontology name: the first mapping's span and application name. Spans are copied
  // because the vector of mappings may reallocate.
  std::unordered_map<std::string, std::pair<Span, std::string>> first_;
};

}  // namespace

ast::MappingFile parse_mappings(FileId file, const SourceManager& sources, Diagnostics& diags) {
  ast::MappingFile result;
  result.file = file;
  FileReporter out(file, sources.text(file), diags);
  if (!out.check_not_binary()) return result;
  out.check_bom();
  MappingReader reader(out);
  text_files::LineReader lines(out.text());
  text_files::Line line;
  while (lines.next(line))
    reader.read_line(line.text, result.mappings);
  return result;
}

}  // namespace ecgc
