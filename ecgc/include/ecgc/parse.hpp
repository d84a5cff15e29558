// Parsers for every ECG file kind. Each reads one file already added to the SourceManager,
// reports problems to `diags` (never throws, never stops at the first error) and returns
// what it could read. See docs/ecg-language.md for the formats and their quirks.
#pragma once

#include <string>

#include "ecgc/ast.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/source.hpp"

namespace ecgc {

// `.grm` (also .ecg, .cxn, .sch). `current_package` is the package in force when the file
// starts and is updated by its `package` statements: the ICSI reader carries it over from
// one file to the next within an import-path group, and so do we.
ast::GrammarFile parse_grammar(FileId file, const SourceManager& sources, Diagnostics& diags,
                               std::string& current_package);

// `.ont`: DEFS: ... INSTS: ... (only type declarations are kept; relations, co-indexations
// and instances are parsed and counted). With `combined` (several ontology files, section
// 5.4) the file is one part of a concatenation: lines holding DEFS: or INSTS: are skipped and
// every statement counts as a definition, as the ICSI loader does.
ast::OntologyFile parse_ontology(FileId file, const SourceManager& sources, Diagnostics& diags,
                                 bool combined = false);

// `.tokens`: `lemma :: Parent :: chain <-- value [:: chain <-- value ...]`.
ast::TokenFile parse_tokens(FileId file, const SourceManager& sources, Diagnostics& diags);

// `.ecgmorph`: `form lemma Infl/Infl [lemma Infl ...]`.
ast::MorphDictionary parse_morph_dictionary(FileId file, const SourceManager& sources,
                                            Diagnostics& diags);

// `.morph`: the inflection table with its Constructional and Meaning sections.
ast::InflectionTable parse_inflection_table(FileId file, const SourceManager& sources,
                                            Diagnostics& diags);

// `.mappings`: `@ontology :: $application`.
ast::MappingFile parse_mappings(FileId file, const SourceManager& sources, Diagnostics& diags);

// `.prefs`, following `include` lines (each included file is added to `sources`).
// Paths in list items are kept as written; the loader resolves them (see load.hpp).
ast::Prefs parse_prefs(FileId file, SourceManager& sources, Diagnostics& diags);

// Parses one value as written in a grammar, token or morph file: `@type`, `"string"`, a bare
// name, or a slot chain. Returns false when `text` is none of these.
bool parse_value_text(std::string_view text, ast::Value& out);
// Splits `a.b.c` into its parts; false when a part is empty or not an identifier.
bool parse_chain_text(std::string_view text, std::vector<std::string>& parts);

}  // namespace ecgc
