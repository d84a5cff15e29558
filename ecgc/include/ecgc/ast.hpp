// The syntax trees of every ECG file kind, as read, with a source span on every node.
// Nothing here is resolved: names are text. See docs/ecg-files.md for the accepted syntax.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ecgc/source.hpp"

namespace ecgc::ast {

struct Name {
  std::string text;
  Span span;
};

// A type written after `:`, `evokes` or in a filler: `Item` or `@cup`.
struct TypeRef {
  std::string name;       // without the '@'
  bool ontology = false;  // written with '@'
  Span span;
};

// `self.m.hue`, `head.f`, `goal`: the components as written (a leading `self` is kept).
struct SlotChain {
  std::vector<std::string> parts;
  Span span;
  std::string text() const;  // parts joined with '.'
};

enum class ConstraintOp : std::uint8_t {
  Identify,        // a <--> b, a <-> b
  Assign,          // a <-- value
  Negate,          // a # value
  Unidirectional,  // a <= value
  Before,          // a before b
  Meets,           // a meets b
};

// The right-hand side of an assignment-like constraint.
struct Value {
  enum class Kind : std::uint8_t { Ontology, String, Name, Chain };
  Kind kind = Kind::String;
  std::string text;  // ontology name without '@'; string with its quotes; a name; a chain
  Span span;
};

struct Constraint {
  ConstraintOp op = ConstraintOp::Identify;
  bool ignored = false;
  SlotChain lhs;
  std::optional<SlotChain> rhs;  // Identify, Before, Meets
  std::optional<Value> value;    // Assign, Negate, Unidirectional
  Span span;
};

struct Role {
  Name name;
  std::optional<TypeRef> type;
  Span span;
};

struct Evoke {
  TypeRef type;
  Name as;
  Span span;
};

enum class ConstituentMarker : std::uint8_t { None, Optional, Extraposed };

struct Constituent {
  ConstituentMarker marker = ConstituentMarker::None;
  Name name;
  Name type;
  std::vector<double> probabilities;  // the [p, q] annotation, as written
  Span annotation_span;
  Span span;
};

// A constructional, form or meaning block (or a schema body).
struct Block {
  bool present = false;
  Span keyword_span;
  std::optional<TypeRef> type;
  std::vector<Evoke> evokes;
  std::vector<Role> roles;
  bool has_constituents_keyword = false;
  std::vector<Constituent> constituents;
  std::vector<Constraint> constraints;
};

enum class DefinitionKind : std::uint8_t { Schema, Construction, Map, Situation };

struct Definition {
  DefinitionKind kind = DefinitionKind::Schema;
  bool general = false;       // `general`/`abstract` (constructions, maps, situations)
  std::string schema_prefix;  // "feature" or "semantic" when written
  Name name;
  std::vector<Name> parents;
  std::string package;  // current package when the definition was read ("global" if none)
  bool package_declared_in_file = false;  // a `package` line preceded it in the same file
  // Schemas, maps and situations use `body`; constructions the three blocks.
  Block body;
  Block constructional;
  Block form;
  Block meaning;
  bool damaged = false;  // a syntax error inside: later checks skip it to avoid cascades
  Span span;             // from the first keyword to the end of the last token
};

struct PackageDecl {
  Name name;
  Span span;
};

struct ImportDecl {
  std::string package;  // the package current when the import was read
  Name name;
  Span span;
};

struct GrammarFile {
  FileId file;
  std::vector<Definition> definitions;
  std::vector<PackageDecl> packages;
  std::vector<ImportDecl> imports;
};

// ---- .ont ----------------------------------------------------------------------------

struct OntologyType {
  Name name;
  std::vector<Name> parents;
  Span span;
};

struct OntologyFile {
  FileId file;
  bool combined = false;            // read as one part of several files (section 5.4)
  std::vector<OntologyType> types;  // in file order; a repeated name replaces the earlier
  std::uint32_t relations = 0;      // rel/fun/eq statements: parsed, not used
  std::uint32_t instances = 0;      // INSTS: statements: parsed, not used
};

// ---- .tokens ---------------------------------------------------------------------------

struct TokenConstraint {
  SlotChain chain;
  Value value;
  Span span;
};

struct TokenEntry {
  Name lemma;
  Name parent;
  std::vector<TokenConstraint> constraints;
  Span span;
};

struct TokenFile {
  FileId file;
  std::vector<TokenEntry> entries;
};

// ---- .ecgmorph -----------------------------------------------------------------------

struct MorphAnalysis {
  std::string lemma;
  std::vector<std::string> inflections;  // sorted, unique
};

struct MorphForm {
  std::string form;
  std::vector<MorphAnalysis> analyses;
  std::uint32_t line = 0;
  Span span;
};

struct MorphDictionary {
  FileId file;
  std::vector<MorphForm> forms;
};

// ---- .morph (inflection table) ---------------------------------------------------------

struct InflectionEntry {
  bool meaning_section = false;  // false: Constructional section
  std::string key;               // canonical: names sorted, joined by ','
  Span key_span;
  std::vector<TokenConstraint> constraints;  // chain <-- value pairs
  std::vector<Name> constructions;
  Span span;
};

struct InflectionTable {
  FileId file;
  std::vector<InflectionEntry> entries;
};

// ---- .mappings -------------------------------------------------------------------------

struct Mapping {
  std::string ontology_name;
  std::string application_name;
  Span span;
};

struct MappingFile {
  FileId file;
  std::vector<Mapping> mappings;
};

// ---- .prefs ----------------------------------------------------------------------------

struct PrefsItem {
  std::string text;
  Span span;  // span.file is the prefs file the item was read from (paths resolve there)
};

struct PrefsSetting {
  std::string key;
  std::string value;  // `"` deleted, trimmed; ends at a second '=' as in the ICSI reader
  Span span;          // the whole line
  Span key_span;
  Span value_span;  // as written (quotes included); empty at the '=' when there is no value
};

struct Prefs {
  FileId file;
  std::string base_dir;                // directory relative paths resolve against
  std::vector<PrefsSetting> settings;  // in file order; repeated keys kept
  std::vector<std::pair<std::string, std::vector<PrefsItem>>> lists;  // recognised lists
  std::vector<PrefsItem> ignored_blocks;  // keys of unrecognised `KEY ::==` blocks
  std::vector<FileId> included_files;     // every file read through `include`, in order

  const PrefsSetting* setting(std::string_view key) const;  // the last one wins
  const std::vector<PrefsItem>* list(std::string_view key) const;
};

}  // namespace ecgc::ast
