#include "ecgc/incremental.hpp"

#include <algorithm>

#include "ecgc/parse.hpp"

namespace ecgc {
namespace {

struct GrammarFilePlace {
  std::size_t group = 0;
  std::size_t index = 0;
};

std::optional<GrammarFilePlace> find_grammar_file(const Project& p, FileId file) {
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const auto& files = p.groups[g].files;
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (files[i].file == file) return GrammarFilePlace{g, i};
    }
  }
  return std::nullopt;
}

template <class Files>
bool holds(const Files& files, FileId file) {
  return std::any_of(files.begin(), files.end(), [&](const auto& f) { return f.file == file; });
}

bool is_prefs_file(const Project& p, FileId file) {
  if (!p.prefs) return false;
  const auto& inc = p.prefs->included_files;
  return p.prefs->file == file || std::find(inc.begin(), inc.end(), file) != inc.end();
}

// The package in force after the first `count` files of a group: the last `package`
// statement among them, or "global" (the loader starts every group so).
std::string package_after(const ImportGroup& group, std::size_t count) {
  for (std::size_t i = count; i-- > 0;) {
    if (!group.files[i].packages.empty()) return group.files[i].packages.back().name.text;
  }
  return "global";
}

void drop_diagnostics_of(Diagnostics& diags, FileId file) {
  auto& items = diags.items();
  items.erase(std::remove_if(items.begin(), items.end(),
                             [&](const Diagnostic& d) { return d.span.file == file; }),
              items.end());
}

// Parses the grammar file at `place` again, then the files after it while the package
// they start with differs from the one they were parsed with.
void reparse_grammar(Project& p, GrammarFilePlace place, Diagnostics& diags) {
  ImportGroup& group = p.groups[place.group];
  for (std::size_t i = place.index; i < group.files.size(); ++i) {
    std::string before_next = package_after(group, i + 1);
    std::string package = package_after(group, i);
    FileId id = group.files[i].file;
    if (i != place.index) drop_diagnostics_of(diags, id);
    group.files[i] = parse_grammar(id, p.sources, diags, package);
    if (package == before_next) break;
  }
}

template <class Files, class Parse>
void reparse_in(Files& files, FileId file, Parse parse) {
  for (auto& f : files) {
    if (f.file == file) f = parse();
  }
}

}  // namespace

FileRole file_role(const Project& p, FileId file) {
  if (is_prefs_file(p, file)) return FileRole::Prefs;
  if (find_grammar_file(p, file)) return FileRole::Grammar;
  if (holds(p.ontologies, file)) return FileRole::Ontology;
  if (holds(p.tokens, file)) return FileRole::Tokens;
  if (holds(p.morphologies, file)) return FileRole::Morphology;
  if (p.inflections && p.inflections->file == file) return FileRole::Inflections;
  if (p.mappings && p.mappings->file == file) return FileRole::Mappings;
  if (p.templates && *p.templates == file) return FileRole::Templates;
  return FileRole::None;
}

Reparse reparse_file(Project& p, FileId file, std::string text, Diagnostics& diags) {
  FileRole role = file_role(p, file);
  if (role == FileRole::None) return Reparse::NotInProject;
  if (role == FileRole::Prefs) return Reparse::NeedsReload;
  drop_diagnostics_of(diags, file);
  p.sources.replace_text(file, std::move(text));
  const SourceManager& src = p.sources;
  switch (role) {
    case FileRole::Grammar:
      reparse_grammar(p, *find_grammar_file(p, file), diags);
      break;
    case FileRole::Ontology:
      reparse_in(p.ontologies, file, [&] {
        bool combined = std::find_if(p.ontologies.begin(), p.ontologies.end(), [&](auto& o) {
                          return o.file == file;
                        })->combined;
        return parse_ontology(file, src, diags, combined);
      });
      break;
    case FileRole::Tokens:
      reparse_in(p.tokens, file, [&] { return parse_tokens(file, src, diags); });
      break;
    case FileRole::Morphology:
      reparse_in(p.morphologies, file, [&] { return parse_morph_dictionary(file, src, diags); });
      break;
    case FileRole::Inflections:
      p.inflections = parse_inflection_table(file, src, diags);
      break;
    case FileRole::Mappings:
      p.mappings = parse_mappings(file, src, diags);
      break;
    case FileRole::Templates:  // read by the template compiler when resolving
    case FileRole::Prefs:
    case FileRole::None:
      break;
  }
  return Reparse::Done;
}

}  // namespace ecgc
