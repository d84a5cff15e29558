// The ontology lattice (ecg-language.md section 5.2): built-in types, declared types with
// their parents, `Individual` as the implicit top; a repeated declaration replaces the
// earlier one, as in the ICSI reader.
#include <algorithm>
#include <array>

#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

constexpr std::array<std::string_view, 8> kBuiltins{
    "Individual", "Interval", "Set", "Singleton", "Group", "Pair", "Multitude", "STRING"};

std::vector<std::string> parent_names(const ast::OntologyType& t) {
  std::vector<std::string> names;
  for (const ast::Name& n : t.parents)
    names.push_back(n.text);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

void resolve_ontology(ResolveContext& ctx) {
  Grammar& g = ctx.grammar;
  auto& index = g.index[static_cast<int>(Lattice::Ontology)];
  for (std::string_view b : kBuiltins) {
    index.emplace(std::string(b), static_cast<std::uint32_t>(g.ontology.size()));
    OntologyTypeInfo info;
    info.name = std::string(b);
    info.builtin = true;
    g.ontology.push_back(std::move(info));
  }
  // The declaration in force for each name (the last one read) and its syntax node.
  std::vector<const ast::OntologyType*> declared(g.ontology.size(), nullptr);
  for (const ast::OntologyFile& file : ctx.project.ontologies) {
    for (const ast::OntologyType& t : file.types) {
      if (!index.contains(t.name.text) &&
          !room_for_definition(ctx, Lattice::Ontology, t.name.span)) {
        continue;
      }
      auto [it, inserted] =
          index.try_emplace(t.name.text, static_cast<std::uint32_t>(g.ontology.size()));
      if (inserted) {
        OntologyTypeInfo info;
        info.name = t.name.text;
        g.ontology.push_back(std::move(info));
        declared.push_back(&t);
        continue;
      }
      const ast::OntologyType* earlier = declared[it->second];
      if (earlier == nullptr) {
        ctx.report("conflicting-ontology-type", t.name.span,
                   "'" + t.name.text +
                       "' is a built-in ontology type; this declaration "
                       "replaces its parents");
      } else if (parent_names(*earlier) != parent_names(t)) {
        auto& d = ctx.report("conflicting-ontology-type", t.name.span,
                             "ontology type '" + t.name.text +
                                 "' is declared again with other parents; this later "
                                 "declaration replaces the earlier one");
        d.notes.push_back({earlier->name.span, "earlier declaration"});
      }
      declared[it->second] = &t;
    }
  }
  const std::uint32_t top = index.at("Individual");
  for (std::uint32_t i = 0; i < g.ontology.size(); ++i) {
    OntologyTypeInfo& info = g.ontology[i];
    const ast::OntologyType* t = declared[i];
    if (t == nullptr) {
      if (i != top) info.parents.push_back(top);
      continue;
    }
    info.span = t->name.span;
    for (const ast::Name& p : t->parents) {
      auto it = index.find(p.text);
      if (it == index.end()) {
        ctx.report("undefined-type", p.span,
                   "parent '" + p.text + "' of ontology type '" + t->name.text +
                       "' is not declared in any ontology file");
        continue;
      }
      if (std::find(info.parents.begin(), info.parents.end(), it->second) == info.parents.end()) {
        info.parents.push_back(it->second);
      }
    }
    if (info.parents.empty() && i != top) info.parents.push_back(top);
  }
}

}  // namespace ecgc::detail
