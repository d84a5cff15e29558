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

// The grammar files read for one IMPORT_PATHS entry, in a deterministic order (paths
// sorted, files before subfolders at each level, by name).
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
  std::vector<ast::TokenFile> tokens;
  std::vector<ast::MorphDictionary> morphologies;
  std::optional<ast::InflectionTable> inflections;
  std::optional<ast::MappingFile> mappings;
  Parameters parameters;
  std::vector<std::string> package_names;  // PACKAGE_NAME items, in order
  std::vector<Span> package_name_spans;
  std::vector<std::string> example_sentences;
};

// Reads everything the prefs file names. Problems (a missing file, a malformed line) are
// reported to `diags`; the project holds whatever could be read. Returns nullopt only when
// the prefs file itself cannot be read.
std::optional<Project> load_project(const std::string& prefs_path, Diagnostics& diags);

// One grammar file on its own (`ecgc check-file`): parsed as its own group, no prefs.
std::optional<Project> load_single_file(const std::string& grm_path, Diagnostics& diags);

}  // namespace ecgc
