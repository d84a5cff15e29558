// Shared state of the resolution passes (resolve*.cpp). Private to ecgc.
#pragma once

#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ecgc/grammar.hpp"

namespace ecgc::detail {

// A definition of any lattice, selected or not, with where it came from; used for the
// precise notes ("X is defined in package P, which the prefs file does not select").
struct DefinitionRef {
  const ast::Definition* def = nullptr;
  std::size_t group = 0;
  bool selected = false;
};

struct ResolveContext {
  ResolveContext(const Project& p, Diagnostics& d, Grammar& g) : project(p), diags(d), grammar(g) {}
  const Project& project;
  Diagnostics& diags;
  Grammar& grammar;
  // Every definition read, selected or not, by name (all lattices).
  std::unordered_multimap<std::string, DefinitionRef> all_definitions;
  std::set<std::string, std::less<>> unselected_packages;  // defined but not wanted
  // Wanted by the closure of the imports, but not reached by the ICSI loader's passes.
  std::set<std::string, std::less<>> unreached_packages;
  // package -> the packages whose files import it
  std::map<std::string, std::vector<std::string>, std::less<>> importers;
  // Undefined names reported so far: the first use is an error, later uses become notes
  // on it, so that one missing package does not bury the output under its consequences.
  struct MissingName {
    std::size_t diagnostic = 0;
    std::size_t more = 0;
  };
  std::unordered_map<std::string, MissingName> missing_names;
  // unknown-package errors, which finish_missing_reports() tells what is left undefined.
  std::vector<std::size_t> unknown_packages;
  // Definitions with a name that did not resolve (a parent, a role, pole or constituent type):
  // what they or their subcases lack may be exactly what the missing type would have brought,
  // so chains through them are not reported again. `resolving` is the definition whose
  // declarations are being resolved, if any.
  TypeSet incomplete[5];
  std::optional<Type> resolving;
  bool over_limit[5] = {};  // too-many-definitions reported for that lattice

  Diagnostic& report(CheckRef check, Span span, std::string message) {
    return diags.report(check, span, std::move(message));
  }
};

// The most types one lattice may hold. Every type keeps the set of its ancestors as a bitset
// over the lattice (and the construction table stores them so), which grows with the square
// of the count: 16384 types take 32 MB, 100,000 would take over a gigabyte. The published
// grammars have fewer than 500 per lattice.
inline constexpr std::size_t kMaxDefinitions = 16384;

// Whether another type fits in lattice `l`; reports too-many-definitions at `span` the first
// time one does not.
bool room_for_definition(ResolveContext& ctx, Lattice l, Span span);

// A file checked on its own has no ontology to check its @types against, nor has a project
// whose ontology file could not be read: its @types are then taken as untyped instead of
// each being reported.
inline bool ontology_unchecked(const ResolveContext& ctx) {
  return ctx.project.ontology_unread || (!ctx.project.prefs && ctx.project.ontologies.empty());
}

// Records that a name of `t` (or of ctx.resolving) did not resolve.
inline void mark_incomplete(ResolveContext& ctx, Type t) {
  ctx.incomplete[static_cast<int>(t.lattice)].insert(t.index);
}
inline void mark_incomplete(ResolveContext& ctx) {
  if (ctx.resolving) mark_incomplete(ctx, *ctx.resolving);
}
// Whether `t` or one of its ancestors has a name that did not resolve.
bool incomplete(const ResolveContext& ctx, Type t);

// resolve_icsi_packages.cpp: for each import path group, the packages the ICSI loader has
// selected when it takes that group's definitions.
std::vector<std::set<std::string, std::less<>>> icsi_declared_packages(const Project& project);
// resolve_packages.cpp: chooses the definitions to keep and fills the lattices' members.
void select_definitions(ResolveContext& ctx);
// resolve_ontology.cpp
void resolve_ontology(ResolveContext& ctx);
// resolve_lattice.cpp: parents, cycles, closure; returns a topological order per lattice.
std::vector<std::uint32_t> close_lattice(ResolveContext& ctx, Lattice lattice);
// resolve_inherit.cpp
void inherit_schemas(ResolveContext& ctx, Lattice lattice, const std::vector<std::uint32_t>& order);
void inherit_constructions(ResolveContext& ctx, const std::vector<std::uint32_t>& order);
// resolve_chains.cpp
void check_constraints(ResolveContext& ctx);
// resolve_lexicon.cpp
void resolve_lexicon(ResolveContext& ctx);
// resolve_checks.cpp
void check_grammar(ResolveContext& ctx);

// Looks `name` up as a type written in a grammar (section 4.2): `@name` in the ontology,
// otherwise in `home` first, then in the schema, map and situation lattices. Reports
// undefined or ambiguous names at `span` (with a note when the name exists elsewhere).
std::optional<Type> resolve_type_name(ResolveContext& ctx, const ast::TypeRef& ref, Lattice home,
                                      std::string_view what);
// A note saying where an unresolved `name` does exist (another lattice, an unselected
// package), or nothing.
void add_where_defined_note(ResolveContext& ctx, Diagnostic& d, std::string_view name);
// Reports a use of the undefined `name`: an error with a where-defined note the first time,
// a note on that error for the next few uses, a count for the rest.
void report_missing(ResolveContext& ctx, CheckRef check, Span span, std::string message,
                    const std::string& name);
// Adds the "N more uses" notes, and to each unknown-package error the names the grammar
// uses but lacks; called once at the end of resolution.
void finish_missing_reports(ResolveContext& ctx);

std::vector<std::string> strip_self(const std::vector<std::string>& parts);

}  // namespace ecgc::detail
