// The files of a served grammar, read from its .prefs file the way ecgc finds them (the
// import folders' grammar files, the ontology, token, morphology, table and template files),
// and where each construction, schema and ontology type is defined in them. The runtime
// does not parse ECG: a definition is found by its header line ("construction Name",
// "general construction Name", "schema Name", "(type name ..."), which is all a browser
// needs to open the source at the right place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace construe::serve {

struct SourceLocation {
  std::string file;  // absolute, normalised
  int line = 0;      // 1-based
  int column = 0;    // 1-based, where the name starts
};

// Every file of the grammar, absolute and normalised, sorted; the prefs file first.
std::vector<std::filesystem::path> grammar_files(const std::filesystem::path& prefs);

// Name -> where it is defined, for constructions and schemas (.grm) and ontology types
// (.ont); a name defined twice keeps its first definition.
std::map<std::string, SourceLocation> definitions(const std::vector<std::filesystem::path>& files);

// A cheap fingerprint of the files' sizes and modification times: it changes when a file
// is saved, added or removed.
std::uint64_t fingerprint(const std::vector<std::filesystem::path>& files);

}  // namespace construe::serve
