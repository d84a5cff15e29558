// Loading a grammar project the way the ICSI loader does (ecg-language.md sections 1, 4.10,
// 5.4, 8): read the prefs file, collect and parse every grammar file of every IMPORT_PATHS
// group in order, the ontology files, token files, word-form dictionaries, the inflection
// table and the mappings. Nothing is resolved here; resolve.hpp does that.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ecgc/ast.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/source.hpp"

namespace ecgc {

// Analyzer parameters from the prefs file, with the ICSI defaults (section 8.2).
struct Parameters {
  bool robust = false;
  int beam_size = 3;
  int beam_width = 3;
  bool variable_beam = false;
  int num_analyses = 3;
  double multi_root_penalty = -10.0;  // always stored negative
  std::optional<double> default_omission_prob;
  bool analyze_in_context = false;
};

// The grammar files read for one IMPORT_PATHS entry. The ICSI loader takes them in
// directory-listing order, which the file system decides; ecgc uses a fixed order instead:
// at each folder level first the files, sorted by name, then the subfolders, sorted by name,
// each walked the same way (depth first). Names compare byte by byte (so `B.grm` comes
// before `a.grm`). A file is a grammar file when its name ends with one of
// GRAMMAR_EXTENSIONS (plain suffix, no dot needed); an entry naming a file is read when its
// name matches. Folders reached twice through links are walked once. The same order is used
// for ONTOLOGY_PATHS folders. Within a group, the package in force carries over from one file
// to the next in this order, starting as "global".
struct ImportGroup {
  std::string path;  // as resolved on disk
  Span prefs_span;   // the IMPORT_PATHS item naming it
  std::vector<ast::GrammarFile> files;
};

struct Project {
  SourceManager sources;
  std::optional<ast::Prefs> prefs;  // absent for a single checked file
  std::string base_dir;
  std::vector<ImportGroup> groups;
  std::vector<ast::OntologyFile> ontologies;
  // An ONTOLOGY_PATHS item named a file that could not be read (already reported): the
  // @types are then not checked, rather than each reported again.
  bool ontology_unread = false;
  std::vector<ast::TokenFile> tokens;
  std::vector<ast::MorphDictionary> morphologies;
  std::optional<ast::InflectionTable> inflections;
  std::optional<ast::MappingFile> mappings;
  std::optional<FileId> templates;  // TEMPLATE_PATH: n-tuple templates (docs/templates.md)
  std::optional<FileId> replies;    // REPLY_PATH: the wording of replies (docs/replies.md)
  Parameters parameters;
  std::vector<std::string> package_names;  // PACKAGE_NAME items, in order
  std::vector<Span> package_name_spans;
  std::vector<std::string> example_sentences;
};

// Reads everything the prefs file names. Problems (a missing file, a malformed line) are
// reported to `diags`; the project holds whatever could be read. Returns nullopt, without a
// diagnostic, only when the prefs file itself cannot be read (the caller says so).
//
// Paths: items of IMPORT_PATHS, ONTOLOGY_PATHS, TOKEN_PATH and MORPHOLOGY_PATH are relative to
// the base folder (the prefs file's folder, or BASE, itself relative to that folder), except
// items written in an included prefs file, which are relative to that file's folder; the
// scalar paths TABLE_PATH and MAPPING_PATH are relative to the base folder. TOKEN_PATH and
// MORPHOLOGY_PATH name files (a folder is an error). With one ontology file it is read as it
// is; with several, only those ending in '.' + the third ONTOLOGY_EXTENSIONS entry, each as
// part of one concatenation (parse_ontology's `combined`). A missing TABLE_PATH is an error
// (the ICSI analyzer needs it). Parameters come from the last setting of each key; a value
// that is not of the key's type is reported and the default kept.
std::optional<Project> load_project(const std::string& prefs_path, Diagnostics& diags);

// One grammar file on its own (`ecgc check-file`): parsed as its own group, no prefs.
// Returns nullopt, without a diagnostic, when the file cannot be read.
std::optional<Project> load_single_file(const std::string& grm_path, Diagnostics& diags);

}  // namespace ecgc
