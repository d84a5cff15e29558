// Morphology (ecg-language.md section 7): the `.ecgmorph` word-form dictionary and the `.morph`
// inflection table. The dictionary can be large (the CELEX one has 72k lines), so its reader
// works on views into the file text and allocates only what the result keeps.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "ecgc/parse.hpp"
#include "parse_text_files.hpp"

namespace ecgc {
namespace {

using text_files::FileReporter;
using text_files::in_quotes;

// ---- .ecgmorph ---------------------------------------------------------------------------

class MorphDictionaryReader {
 public:
  explicit MorphDictionaryReader(FileReporter& out) : out_(out) {}

  void read_line(const text_files::Line& raw, std::vector<ast::MorphForm>& forms) {
    std::string_view line = text_files::trim(raw.text);
    if (line.empty() || line.front() == '#') return;
    bool repair = report_invalid_utf8(line);
    text_files::split_words(line, words_);
    if (words_.size() < 3) {
      out_.report("morph-bad-format", line,
                  "a word-form line needs at least three fields: form lemma Inflection");
      return;
    }
    if (words_.size() % 2 == 0) {
      out_.report("morph-bad-format", words_.back(),
                  "the lemma " + in_quotes(words_.back()) + " has no inflection after it");
      return;
    }
    ast::MorphForm form;
    form.form = repair ? text_files::replace_invalid_utf8(words_[0]) : std::string(words_[0]);
    form.line = raw.number;
    form.span = out_.span(line);
    form.analyses.reserve((words_.size() - 1) / 2);
    for (std::size_t i = 1; i + 1 < words_.size(); i += 2) {
      ast::MorphAnalysis analysis;
      if (!read_inflections(words_[i + 1], analysis.inflections)) return;
      analysis.lemma =
          repair ? text_files::replace_invalid_utf8(words_[i]) : std::string(words_[i]);
      form.analyses.push_back(std::move(analysis));
    }
    forms.push_back(std::move(form));
  }

 private:
  // The ICSI reader decodes bytes that are not UTF-8 as U+FFFD and keeps the line; so does
  // ecgc, with a warning: such a form matches no typed word, such a lemma no token. In an
  // inflection name they are a malformed name, as any character that is not a letter.
  bool report_invalid_utf8(std::string_view line) {
    std::size_t bad = text_files::find_invalid_utf8(line);
    if (bad == std::string_view::npos) return false;
    out_.report("morph-invalid-utf8", line.substr(bad, text_files::invalid_utf8_run(line, bad)),
                "bytes that are not valid UTF-8 in a word-form line; the ICSI reader reads "
                "them as U+FFFD and keeps the line, and so does ecgc, so no typed word "
                "matches this form: save the file as UTF-8");
    return true;
  }

  // `Singular/PresentTense/ThirdPerson` (or with ','): a set, stored sorted.
  bool read_inflections(std::string_view field, std::vector<std::string>& out) {
    out.reserve(1 + static_cast<std::size_t>(std::count_if(
                        field.begin(), field.end(), [](char c) { return c == '/' || c == ','; })));
    std::size_t start = 0;
    while (start <= field.size()) {
      std::size_t end = field.find_first_of("/,", start);
      if (end == std::string_view::npos) end = field.size();
      std::string_view name = field.substr(start, end - start);
      if (!text_files::is_name(name)) {
        out_.report("morph-bad-format", name.empty() ? field : name,
                    name.empty() ? "an empty inflection name in " + in_quotes(field)
                                 : "the inflection name " + in_quotes(name) + " is not a name");
        return false;
      }
      out.emplace_back(name);
      start = end + 1;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return true;
  }

  FileReporter& out_;
  std::vector<std::string_view> words_;  // reused from line to line
};

// ---- .morph ------------------------------------------------------------------------------

// The first complete entry of an inflection key in one section, to report repeats.
struct KeyUse {
  Span span;
  std::string constraints_text;
};

class InflectionTableReader {
 public:
  InflectionTableReader(FileReporter& out, ast::InflectionTable& table)
      : out_(out), table_(table) {}

  void read_line(std::string_view raw) {
    std::string_view line = text_files::trim(raw);
    if (line.empty() || line.front() == '#') return;
    if (!out_.check_utf8(line)) return;
    if (line == "Constructional" || line == "Meaning") {
      open_section(line);
      return;
    }
    if (!in_section_) {
      // The ICSI reader takes every line before 'Meaning' for the Constructional section,
      // whether or not a 'Constructional' line opens it.
      out_.report("inflection-before-section", line,
                  "an entry before the first section line; the ICSI reader reads it as part of "
                  "the Constructional section, and so does ecgc");
      implicit_constructional_ = true;
      in_section_ = true;
      meaning_ = false;
    }
    ast::InflectionEntry entry;
    bool ok = read_entry(line, entry);
    // A malformed entry whose key could be read still counts for pairing the sections, so
    // that its error is not followed by a misleading "missing in the other section".
    if (!entry.key.empty()) {
      auto& keys = entry.meaning_section ? meaning_keys_ : constructional_keys_;
      keys.try_emplace(entry.key, entry.key_span);
    }
    if (!ok) return;
    report_repeat(entry, fields_[1]);
    table_.entries.push_back(std::move(entry));
  }

  void finish() {
    Span at_end = out_.end_of_text();
    if (!seen_constructional_ && !implicit_constructional_) {
      out_.report("inflection-bad-format", at_end,
                  "the table has no 'Constructional' section; the analyzer needs both "
                  "sections");
    }
    if (!seen_meaning_) {
      out_.report("inflection-bad-format", at_end,
                  "the table has no 'Meaning' section; the analyzer needs both sections");
    }
    if ((seen_constructional_ || implicit_constructional_) && seen_meaning_) {
      report_unpaired_keys();
    }
  }

 private:
  void open_section(std::string_view name) {
    bool meaning = name == "Meaning";
    bool& seen = meaning ? seen_meaning_ : seen_constructional_;
    if (seen) {
      out_.report("inflection-bad-format", name,
                  "a second '" + std::string(name) + "' section line");
    } else if (!meaning && seen_meaning_) {
      out_.report("inflection-bad-format", name,
                  "a 'Constructional' line after 'Meaning': the ICSI reader reads the Meaning "
                  "section to the end of the file and stops at this line");
    }
    seen = true;
    in_section_ = true;
    meaning_ = meaning;
  }

  bool read_entry(std::string_view line, ast::InflectionEntry& entry) {
    text_files::split_trimmed(line, "::", fields_);
    if (fields_.size() < 3) {
      out_.report("inflection-bad-format", line,
                  "an inflection entry needs three '::'-separated fields: "
                  "Key :: chain, value, ... :: Construction, ...");
      return false;
    }
    if (fields_.size() > 3) {
      auto extra = static_cast<std::size_t>(fields_[3].data() - line.data());
      out_.report("inflection-extra-field", line.substr(extra),
                  "an inflection entry has three '::'-separated fields; the ICSI reader "
                  "ignores everything after the third, and so does ecgc");
      fields_.resize(3);
    }
    entry.meaning_section = meaning_;
    entry.span = out_.span(line);
    return read_key(fields_[0], line, entry) && read_constraints(fields_[1], entry) &&
           read_constructions(fields_[2], line, entry);
  }

  // The key must already be canonical (names sorted by code unit, joined by ',' without
  // blanks): the analyzer looks keys up in that form, so any other spelling never matches.
  bool read_key(std::string_view field, std::string_view line, ast::InflectionEntry& entry) {
    if (field.empty()) {
      out_.report("inflection-key-never-matches", out_.span(line.substr(0, 0)),
                  "the inflection key is missing; no word form ever matches the entry, in the "
                  "ICSI analyzer or in ecgc");
      return false;
    }
    std::vector<std::string_view> names;
    text_files::split_trimmed(field, ",", names);
    bool all_names = std::all_of(names.begin(), names.end(), text_files::is_name);
    std::sort(names.begin(), names.end());
    std::string canonical;
    for (std::string_view name : names) {
      if (!canonical.empty()) canonical += ',';
      canonical += name;
    }
    // Kept as written: the ICSI reader keeps it so, and a key in any other form than the
    // canonical one is never looked up, in the ICSI analyzer or in ours.
    entry.key = std::string(field);
    entry.key_span = out_.span(field);
    if (canonical != field || !all_names) {
      out_.report("inflection-key-never-matches", field,
                  "the inflection key " + in_quotes(field) +
                      (all_names ? " is not in canonical form (write " + in_quotes(canonical) +
                                       ": names sorted, ',' without blanks)"
                                 : " holds a blank or an empty name") +
                      "; no word form ever matches it, in the ICSI analyzer or in ecgc");
    }
    return true;
  }

  // `"plural",, self.voice`: split at ", " as the ICSI reader splits, the doubled comma stays
  // on the value. ecgc reads the value without it, as the author meant.
  void drop_stray_commas(std::vector<std::string_view>& parts) {
    for (std::string_view& part : parts) {
      std::size_t keep = part.find_last_not_of(',');
      if (keep == std::string_view::npos || keep + 1 == part.size()) continue;
      out_.report("inflection-stray-comma", part.substr(keep + 1),
                  "a stray ',' after " + in_quotes(part.substr(0, keep + 1)) +
                      " (a doubled comma); the ICSI reader splits at ', ' and keeps it on "
                      "the value; ecgc reads the value without it");
      part = part.substr(0, keep + 1);
    }
  }

  // `chain, value, chain, value ...` split at ", "; a lone "," means no constraints.
  bool read_constraints(std::string_view field, ast::InflectionEntry& entry) {
    if (field == ",") return true;
    if (field.empty()) {
      out_.report("inflection-empty-constraints", entry.span,
                  "the constraint field is empty; the ICSI reader reads no constraint from it, "
                  "and so does ecgc (write ',' for an entry without constraints)");
      return true;
    }
    std::vector<std::string_view> parts;
    text_files::split_trimmed(field, ", ", parts);
    drop_stray_commas(parts);
    if (parts.size() % 2 != 0) {
      // The ICSI analyzer walks the items two by two and never reaches a last, unpaired one.
      out_.report("inflection-unpaired-item", parts.back().empty() ? field : parts.back(),
                  "the constraints are chain, value pairs, and " + in_quotes(parts.back()) +
                      " is left over (" + std::to_string(parts.size()) +
                      " items split at ', '); the ICSI analyzer ignores it, and so does ecgc");
      parts.pop_back();
    }
    for (std::size_t i = 0; i < parts.size(); i += 2) {
      ast::TokenConstraint c;
      if (!text_files::read_chain(parts[i], out_, c.chain)) {
        out_.report("inflection-bad-format", parts[i].empty() ? field : parts[i],
                    "expected a slot chain, found " + in_quotes(parts[i]));
        return false;
      }
      auto problem = text_files::read_value(parts[i + 1], out_, c.value);
      if (problem != text_files::ValueProblem::None) {
        out_.report("inflection-bad-format", parts[i + 1].empty() ? field : parts[i + 1],
                    text_files::value_problem_text(problem, parts[i + 1]));
        return false;
      }
      auto begin = static_cast<std::size_t>(parts[i].data() - out_.text().data());
      auto end =
          static_cast<std::size_t>(parts[i + 1].data() + parts[i + 1].size() - out_.text().data());
      c.span = out_.span(begin, end);
      entry.constraints.push_back(std::move(c));
    }
    return true;
  }

  bool read_constructions(std::string_view field, std::string_view line,
                          ast::InflectionEntry& entry) {
    if (field.empty()) {
      out_.report("inflection-bad-format", out_.span_at_end(line),
                  "the construction list (third field) is empty");
      return false;
    }
    std::vector<std::string_view> names;
    text_files::split_trimmed(field, ", ", names);
    // Any text is kept as a name, as the ICSI reader keeps it: `Noun,Verb` (no blank after the
    // comma) is one name that no construction has (inflection-unknown-construction).
    for (std::string_view name : names) {
      if (name.empty()) continue;
      entry.constructions.push_back(ast::Name{std::string(name), out_.span(name)});
    }
    return true;
  }

  // A key twice in one section: only one of the entries can take effect.
  void report_repeat(const ast::InflectionEntry& entry, std::string_view constraints) {
    auto& seen = entry.meaning_section ? meaning_entries_ : constructional_entries_;
    auto [it, inserted] =
        seen.try_emplace(entry.key, KeyUse{entry.key_span, std::string(constraints)});
    if (inserted) return;
    bool same = it->second.constraints_text == constraints;
    std::string section = entry.meaning_section ? "Meaning" : "Constructional";
    Diagnostic* d = out_.report(
        "inflection-repeated-key", entry.key_span,
        "the inflection " + in_quotes(entry.key) + " appears again in the " + section + " section" +
            (same ? std::string(" with the same constraints")
                  : std::string(" with other constraints; only one entry can take effect")));
    if (d) d->notes.push_back(Note{it->second.span, "first entry for this inflection"});
  }

  // The analyzer needs an inflection in both sections (A13): one in a single section fails
  // at the first word that has it.
  void report_unpaired_keys() {
    auto report_missing = [&](const std::map<std::string, Span>& have,
                              const std::map<std::string, Span>& other,
                              std::string_view missing_section) {
      for (const auto& [key, span] : have) {
        if (other.count(key) != 0) continue;
        out_.report("inflection-in-one-section", span,
                    "the inflection " + in_quotes(key) + " has no entry in the " +
                        std::string(missing_section) +
                        " section; a word with it stops the analyzer");
      }
    };
    report_missing(constructional_keys_, meaning_keys_, "Meaning");
    report_missing(meaning_keys_, constructional_keys_, "Constructional");
  }

  FileReporter& out_;
  ast::InflectionTable& table_;
  std::vector<std::string_view> fields_;
  bool in_section_ = false;
  bool meaning_ = false;
  bool seen_constructional_ = false;
  bool implicit_constructional_ = false;  // entries came before any section line
  bool seen_meaning_ = false;
  // Per section: every key read (first span), and the first complete entry of each key.
  std::map<std::string, Span> constructional_keys_;
  std::map<std::string, Span> meaning_keys_;
  std::map<std::string, KeyUse> constructional_entries_;
  std::map<std::string, KeyUse> meaning_entries_;
};

}  // namespace

ast::MorphDictionary parse_morph_dictionary(FileId file, const SourceManager& sources,
                                            Diagnostics& diags) {
  ast::MorphDictionary result;
  result.file = file;
  FileReporter out(file, sources.text(file), diags);
  if (!out.check_not_binary()) return result;
  out.check_bom();
  std::string_view text = out.text();
  // Real dictionaries average about 55 bytes a line; garbage with many empty lines must not
  // make us reserve a form per byte.
  result.forms.reserve(text.size() / 48 + 1);
  MorphDictionaryReader reader(out);
  text_files::LineReader lines(text);
  text_files::Line line;
  while (lines.next(line))
    reader.read_line(line, result.forms);
  return result;
}

ast::InflectionTable parse_inflection_table(FileId file, const SourceManager& sources,
                                            Diagnostics& diags) {
  ast::InflectionTable result;
  result.file = file;
  FileReporter out(file, sources.text(file), diags);
  if (!out.check_not_binary()) return result;
  out.check_bom();
  InflectionTableReader reader(out, result);
  text_files::LineReader lines(out.text());
  text_files::Line line;
  while (lines.next(line))
    reader.read_line(line.text);
  reader.finish();
  return result;
}

}  // namespace ecgc
