// Names by source position, for an editor: every place a grammar, ontology or token file
// names a type, a role or a constituent, tied to where that is declared. Roles are found
// through inheritance (a role used in a subcase leads to the schema that declared it) and
// along slot chains (`self.m.category`: the meaning pole's type, then its role).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ecgc/grammar.hpp"

namespace ecgc {

enum class SymbolKind : std::uint8_t { Type, Role, Constituent };

// One name as written, and what it stands for.
struct Occurrence {
  Span at;  // the name as written (without a leading '@')
  SymbolKind kind = SymbolKind::Type;
  std::string name;
  // Where the named thing is declared: a definition's or ontology type's name, a role's, an
  // evoked element's or a constituent's name. No file for the built-in ontology types.
  Span declaration;
  std::optional<Type> type;   // a Type: the type named; a role or constituent: its type
  std::optional<Type> owner;  // a role or constituent: the definition it was found in
  bool declares = false;      // this is the declaration itself
  // Whether two occurrences name the same thing.
  bool same_target(const Occurrence& other) const;
};

// Every occurrence in the project, sorted by file and position.
struct SymbolIndex {
  std::vector<Occurrence> occurrences;
};

// Builds the index of a resolved project (`grammar` must come from resolving `project`).
SymbolIndex index_symbols(const Project& project, const Grammar& grammar);

// The occurrence whose name touches `offset` (the cursor may stand just after it).
const Occurrence* occurrence_at(const SymbolIndex& index, FileId file, std::uint32_t offset);

// Every occurrence of what `target` names, its declaration included, in index order.
std::vector<const Occurrence*> references_to(const SymbolIndex& index, const Occurrence& target);

// The selected definition (schema, construction, map or situation) written in `file` whose
// text holds `offset`, or else the last one starting before it (a definition being typed).
std::optional<Type> definition_at(const Project& project, const Grammar& grammar, FileId file,
                                  std::uint32_t offset);

// The definition's own syntax tree; nullptr for ontology types.
const ast::Definition* definition_of(const Grammar& grammar, Type type);

// The span of a type's name where it is declared (no file for built-in ontology types).
Span declaration_of(const Grammar& grammar, Type type);

}  // namespace ecgc
