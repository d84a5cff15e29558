// Re-reading one changed file of a loaded project, as an editor changes it: only that file
// is parsed again (and, for a grammar file whose package in force at its end changed, the
// files after it in its import group, which inherit that package). The caller resolves the
// project again afterwards: a Grammar resolved before points into the replaced syntax tree.
#pragma once

#include <string>

#include "ecgc/diagnostic.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

// The part a file plays in a project.
enum class FileRole : std::uint8_t {
  None,  // not part of the project
  Prefs,
  Grammar,
  Ontology,
  Tokens,
  Morphology,
  Inflections,
  Mappings,
  Templates,
};

FileRole file_role(const Project& project, FileId file);

enum class Reparse : std::uint8_t {
  Done,          // the file's syntax tree and its diagnostics in `load_diags` are replaced
  NotInProject,  // nothing changed
  NeedsReload,   // a prefs file: the project must be loaded again (load_project)
};

// Replaces the text of `file` and parses it again. `load_diags` holds the diagnostics of
// loading and parsing (what load_project reported); the file's old ones are dropped from it
// and its new ones added, so that resolving again gives the whole picture.
Reparse reparse_file(Project& project, FileId file, std::string text, Diagnostics& load_diags);

}  // namespace ecgc
