// The grammar projects a language server holds: each loaded from its prefs file (or one
// grammar file on its own), resolved, indexed, with the editor's unsaved texts in place of
// the files on disk. An edit re-parses the changed file only, then resolves again.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lookup.hpp"

namespace ecgc::lsp {

// Time spent bringing a project up to date, for the log and the benchmark.
struct Timing {
  double parse_ms = 0;
  double resolve_ms = 0;
  double index_ms = 0;
  double total() const { return parse_ms + resolve_ms + index_ms; }
};

struct LoadedProject {
  std::string prefs_path;  // normal path; empty for a file checked on its own
  Project project;
  Diagnostics load_diags;  // loading and parsing, kept per file by reparse_file
  Grammar grammar;         // points into `project`: resolved again after every change
  SymbolIndex symbols;
  Diagnostics diags;                    // everything, suppression comments applied, sorted
  std::map<std::string, FileId> files;  // normal path -> file
  Timing last;

  FileId file(const std::string& normal) const;
};

// Reads a project from its prefs file; nullptr when that file cannot be read.
std::unique_ptr<LoadedProject> load_prefs_project(const std::string& prefs_path);
// One grammar file on its own (ecgc check-file); nullptr when it cannot be read.
std::unique_ptr<LoadedProject> load_file_project(const std::string& path);
// The same for a grammar file known only by its text (not saved yet).
std::unique_ptr<LoadedProject> load_text_project(const std::string& path, const std::string& text);

// Puts `text` in place of the file's contents and brings the project up to date. False when
// the file is not part of the project. A prefs file reloads the project from disk (its
// unsaved text is not used); `texts` are the editor's texts to put back in after that.
bool update_file(std::unique_ptr<LoadedProject>& p, const std::string& normal, std::string text,
                 const std::map<std::string, std::string>& texts);

// Resolves, checks and indexes again (after the syntax trees changed).
void refresh(LoadedProject& p);

}  // namespace ecgc::lsp
