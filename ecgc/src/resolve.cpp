#include <algorithm>

#include "ecgc/grammar.hpp"
#include "ecgc/replies.hpp"
#include "ecgc/templates.hpp"
#include "resolve_internal.hpp"

namespace ecgc {

std::string_view lattice_name(Lattice l) {
  switch (l) {
    case Lattice::Schema:
      return "schema";
    case Lattice::Construction:
      return "construction";
    case Lattice::Map:
      return "map";
    case Lattice::Situation:
      return "situation";
    case Lattice::Ontology:
      return "ontology type";
  }
  return "?";
}

Lattice lattice_of(ast::DefinitionKind k) {
  switch (k) {
    case ast::DefinitionKind::Schema:
      return Lattice::Schema;
    case ast::DefinitionKind::Construction:
      return Lattice::Construction;
    case ast::DefinitionKind::Map:
      return Lattice::Map;
    case ast::DefinitionKind::Situation:
      return Lattice::Situation;
  }
  return Lattice::Schema;
}

bool ConstraintInfo::overridable() const {
  if (source == nullptr) return true;
  return source->op == ast::ConstraintOp::Assign || source->op == ast::ConstraintOp::Negate ||
         source->op == ast::ConstraintOp::Unidirectional;
}

std::optional<Type> Grammar::find(Lattice lattice, std::string_view name) const {
  const auto& ix = index[static_cast<int>(lattice)];
  auto it = ix.find(std::string(name));
  if (it == ix.end()) return std::nullopt;
  return Type{lattice, it->second};
}

std::string_view Grammar::name(Type t) const {
  if (!t.valid()) return "?";
  switch (t.lattice) {
    case Lattice::Schema:
      return schemas[t.index].name;
    case Lattice::Construction:
      return constructions[t.index].name;
    case Lattice::Map:
      return maps[t.index].name;
    case Lattice::Situation:
      return situations[t.index].name;
    case Lattice::Ontology:
      return ontology[t.index].name;
  }
  return "?";
}

std::size_t Grammar::lattice_size(Lattice l) const {
  switch (l) {
    case Lattice::Schema:
      return schemas.size();
    case Lattice::Construction:
      return constructions.size();
    case Lattice::Map:
      return maps.size();
    case Lattice::Situation:
      return situations.size();
    case Lattice::Ontology:
      return ontology.size();
  }
  return 0;
}

bool Grammar::subtype(Type sub, Type super) const {
  if (sub.lattice != super.lattice || !sub.valid() || !super.valid()) return false;
  const auto& anc = ancestors[static_cast<int>(sub.lattice)];
  if (sub.index >= anc.size()) return sub.index == super.index;
  return anc[sub.index].contains(super.index);
}

bool Grammar::comparable(Type a, Type b) const {
  return subtype(a, b) || subtype(b, a);
}

namespace {

void find_special_constructions(Grammar& g) {
  auto find = [&](Lattice l, std::string_view n) {
    auto t = g.find(l, n);
    return t ? t->index : kNoIndex;
  };
  g.root = find(Lattice::Construction, "ROOT");
  g.general_type_cxn = find(Lattice::Construction, "GeneralTypeCxn");
  g.number_type = find(Lattice::Construction, "NumberType");
  g.morph = find(Lattice::Construction, "Morph");
  g.discourse_segment = find(Lattice::Schema, "Discourse_Segment");
}

void mark_morph_constructions(Grammar& g) {
  if (g.morph == kNoIndex) return;
  for (std::uint32_t i = 0; i < g.constructions.size(); ++i) {
    g.constructions[i].morph =
        g.subtype(Type{Lattice::Construction, i}, Type{Lattice::Construction, g.morph});
  }
}

void find_unknown_word(Grammar& g) {
  for (std::uint32_t i = 0; i < g.constructions.size(); ++i) {
    const ConstructionInfo& c = g.constructions[i];
    if (c.lexical() && c.orth && *c.orth == "\"UNKNOWN-ITEM\"") {
      g.unknown_word = i;
      return;
    }
  }
}

}  // namespace

Grammar resolve(const Project& project, Diagnostics& diags) {
  Grammar g;
  g.parameters = project.parameters;
  g.example_sentences = project.example_sentences;
  if (project.mappings) {
    for (const ast::Mapping& m : project.mappings->mappings) {
      g.mappings.emplace_back(m.ontology_name, m.application_name);
    }
  }
  detail::ResolveContext ctx(project, diags, g);
  detail::select_definitions(ctx);
  detail::resolve_ontology(ctx);
  detail::close_lattice(ctx, Lattice::Ontology);
  find_special_constructions(g);
  for (Lattice l : {Lattice::Schema, Lattice::Map, Lattice::Situation}) {
    std::vector<std::uint32_t> order = detail::close_lattice(ctx, l);
    detail::inherit_schemas(ctx, l, order);
  }
  std::vector<std::uint32_t> order = detail::close_lattice(ctx, Lattice::Construction);
  mark_morph_constructions(g);
  detail::inherit_constructions(ctx, order);
  find_unknown_word(g);
  detail::check_constraints(ctx);
  detail::resolve_lexicon(ctx);
  detail::check_grammar(ctx);
  detail::finish_missing_reports(ctx);
  g.templates = compile_templates(project, g, diags);
  g.replies = compile_replies(project, g, diags);
  return g;
}

}  // namespace ecgc
