// The symbol index behind an editor's navigation (lookup.hpp): one walk over every syntax
// tree of a resolved project, naming what each type name, chain step and constituent stands
// for. Chain steps follow find_step() (grammar.hpp) but keep where each step is declared.
#include "ecgc/lookup.hpp"

#include <algorithm>
#include <tuple>

namespace ecgc {

bool Occurrence::same_target(const Occurrence& other) const {
  if (kind != other.kind) return false;
  if (kind == SymbolKind::Type) return type == other.type;
  return declaration == other.declaration;
}

const ast::Definition* definition_of(const Grammar& g, Type t) {
  if (!t.valid() || t.index >= g.lattice_size(t.lattice)) return nullptr;
  switch (t.lattice) {
    case Lattice::Schema:
      return g.schemas[t.index].def;
    case Lattice::Map:
      return g.maps[t.index].def;
    case Lattice::Situation:
      return g.situations[t.index].def;
    case Lattice::Construction:
      return g.constructions[t.index].def;
    case Lattice::Ontology:
      return nullptr;
  }
  return nullptr;
}

Span declaration_of(const Grammar& g, Type t) {
  if (t.lattice == Lattice::Ontology) {
    return t.valid() && t.index < g.ontology.size() ? g.ontology[t.index].span : Span{};
  }
  const ast::Definition* def = definition_of(g, t);
  return def ? def->name.span : Span{};
}

namespace {

// Where a chain step leads: the declaration of the role, evoked element or constituent it
// names, and that one's type. Poles (m, f) and DS lead on without a declaration to show.
struct StepTarget {
  SymbolKind kind = SymbolKind::Role;
  const Span* declaration = nullptr;
  std::optional<Type> type;
};

const RoleInfo* find_role(const std::vector<RoleInfo>& roles, std::string_view name) {
  for (const RoleInfo& r : roles) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::optional<StepTarget> role_target(const RoleInfo* r) {
  if (!r) return std::nullopt;
  return StepTarget{SymbolKind::Role, &r->span, r->type};
}

std::optional<StepTarget> step_target(const Grammar& g, Type context, std::string_view name) {
  if (!context.valid() || context.index >= g.lattice_size(context.lattice)) return std::nullopt;
  switch (context.lattice) {
    case Lattice::Schema:
      return role_target(find_role(g.schemas[context.index].roles, name));
    case Lattice::Map:
      return role_target(find_role(g.maps[context.index].roles, name));
    case Lattice::Situation:
      return role_target(find_role(g.situations[context.index].roles, name));
    case Lattice::Ontology:
      return std::nullopt;
    case Lattice::Construction:
      break;
  }
  const ConstructionInfo& c = g.constructions[context.index];
  if (name == "m") return StepTarget{SymbolKind::Role, nullptr, c.meaning_type};
  if (name == "f") return StepTarget{SymbolKind::Role, nullptr, c.form_type};
  for (const ConstituentInfo& k : c.constituents) {
    if (k.name != name) continue;
    std::optional<Type> t;
    if (k.type != kNoIndex) t = Type{Lattice::Construction, k.type};
    return StepTarget{SymbolKind::Constituent, &k.span, t};
  }
  if (c.constructional_type && c.constructional_type->lattice == Lattice::Schema) {
    if (auto s = role_target(find_role(g.schemas[c.constructional_type->index].roles, name))) {
      return s;
    }
  }
  if (auto s = role_target(find_role(c.evokes, name))) return s;
  if (name == "DS" && g.discourse_segment != kNoIndex) {
    return StepTarget{SymbolKind::Role, nullptr, Type{Lattice::Schema, g.discourse_segment}};
  }
  return std::nullopt;
}

class Indexer {
 public:
  Indexer(const Project& p, const Grammar& g, std::vector<Occurrence>& out)
      : p_(p), g_(g), out_(out) {}

  void run() {
    for (const ImportGroup& group : p_.groups) {
      for (const ast::GrammarFile& file : group.files) {
        for (const ast::Definition& def : file.definitions)
          definition(def);
      }
    }
    for (const ast::OntologyFile& file : p_.ontologies) {
      for (const ast::OntologyType& t : file.types) {
        name_ref(t.name, Lattice::Ontology, true);
        for (const ast::Name& parent : t.parents)
          name_ref(parent, Lattice::Ontology, false);
      }
    }
    for (const ast::TokenFile& file : p_.tokens) {
      for (const ast::TokenEntry& e : file.entries)
        token(e);
    }
    if (p_.inflections) {
      for (const ast::InflectionEntry& e : p_.inflections->entries) {
        for (const ast::Name& c : e.constructions)
          name_ref(c, Lattice::Construction, false);
      }
    }
  }

 private:
  void add_type(Span at, std::string name, Type t, bool declares) {
    Occurrence o;
    o.at = at;
    o.kind = SymbolKind::Type;
    o.name = std::move(name);
    o.declaration = declaration_of(g_, t);
    o.type = t;
    o.declares = declares;
    out_.push_back(std::move(o));
  }

  // A name written as a type: `home` first, then (outside the ontology) a schema, as the
  // resolver looks it up.
  void name_ref(const ast::Name& n, Lattice home, bool declares) {
    std::optional<Type> t = g_.find(home, n.text);
    if (!t && home != Lattice::Ontology) t = g_.find(Lattice::Schema, n.text);
    if (t) add_type(n.span, n.text, *t, declares);
  }

  Span without_at(Span s) const {
    std::string_view text = p_.sources.text(s.file);
    if (s.begin < text.size() && text[s.begin] == '@' && s.begin < s.end) ++s.begin;
    return s;
  }

  void type_ref(const ast::TypeRef& r, Lattice home) {
    if (r.ontology) {
      if (auto t = g_.find(Lattice::Ontology, r.name)) {
        add_type(without_at(r.span), r.name, *t, false);
      }
      return;
    }
    name_ref(ast::Name{r.name, r.span}, home, false);
  }

  void value(const ast::Value& v) {
    if (v.kind == ast::Value::Kind::Ontology) {
      if (auto t = g_.find(Lattice::Ontology, v.text)) {
        add_type(without_at(v.span), v.text, *t, false);
      }
    } else if (v.kind == ast::Value::Kind::Name) {
      name_ref(ast::Name{v.text, v.span}, Lattice::Schema, false);
    }
  }

  // The span of each part of a chain, found in its text (blanks around dots are tolerated).
  std::vector<Span> part_spans(const ast::SlotChain& chain) const {
    std::vector<Span> spans;
    std::string_view text = p_.sources.text(chain.span.file);
    std::size_t pos = chain.span.begin;
    for (const std::string& part : chain.parts) {
      std::size_t at = text.find(part, pos);
      if (at == std::string_view::npos || at + part.size() > chain.span.end) break;
      spans.push_back(Span{chain.span.file, static_cast<std::uint32_t>(at),
                           static_cast<std::uint32_t>(at + part.size())});
      pos = at + part.size();
    }
    return spans;
  }

  void chain(const ast::SlotChain& c, Type context) {
    std::vector<Span> spans = part_spans(c);
    std::optional<Type> current = context;
    for (std::size_t i = 0; i < spans.size(); ++i) {
      if (i == 0 && c.parts[0] == "self") continue;
      if (!current) return;
      std::optional<StepTarget> step = step_target(g_, *current, c.parts[i]);
      if (!step) return;
      if (step->declaration) {
        Occurrence o;
        o.at = spans[i];
        o.kind = step->kind;
        o.name = c.parts[i];
        o.declaration = *step->declaration;
        o.type = step->type;
        o.owner = current;
        o.declares = o.declaration == o.at;
        out_.push_back(std::move(o));
      }
      current = step->type;
    }
  }

  void declare_member(const ast::Name& n, SymbolKind kind, std::optional<Type> type, Type owner) {
    Occurrence o;
    o.at = n.span;
    o.kind = kind;
    o.name = n.text;
    o.declaration = n.span;
    o.type = type;
    o.owner = owner;
    o.declares = true;
    out_.push_back(std::move(o));
  }

  std::optional<Type> resolved(const ast::TypeRef& r, Lattice home) const {
    if (r.ontology) return g_.find(Lattice::Ontology, r.name);
    if (auto t = g_.find(home, r.name)) return t;
    return g_.find(Lattice::Schema, r.name);
  }

  void block(const ast::Block& b, std::optional<Type> self) {
    if (b.type) type_ref(*b.type, Lattice::Schema);
    for (const ast::Evoke& e : b.evokes) {
      type_ref(e.type, Lattice::Schema);
      if (self) declare_member(e.as, SymbolKind::Role, resolved(e.type, Lattice::Schema), *self);
    }
    for (const ast::Role& r : b.roles) {
      if (r.type) type_ref(*r.type, Lattice::Schema);
      std::optional<Type> t = r.type ? resolved(*r.type, Lattice::Schema) : std::nullopt;
      if (self) declare_member(r.name, SymbolKind::Role, t, *self);
    }
    for (const ast::Constituent& k : b.constituents) {
      name_ref(k.type, Lattice::Construction, false);
      if (self) {
        declare_member(k.name, SymbolKind::Constituent, g_.find(Lattice::Construction, k.type.text),
                       *self);
      }
    }
    for (const ast::Constraint& c : b.constraints) {
      if (self) chain(c.lhs, *self);
      if (self && c.rhs) chain(*c.rhs, *self);
      if (c.value) value(*c.value);
    }
  }

  void definition(const ast::Definition& def) {
    Lattice l = lattice_of(def.kind);
    std::optional<Type> self = g_.find(l, def.name.text);
    if (self && definition_of(g_, *self) != &def) self.reset();  // not selected, or a duplicate
    if (self) add_type(def.name.span, def.name.text, *self, true);
    for (const ast::Name& parent : def.parents)
      name_ref(parent, l, false);
    for (const ast::Block* b : {&def.body, &def.constructional, &def.form, &def.meaning}) {
      if (b->present) block(*b, self);
    }
  }

  void token(const ast::TokenEntry& e) {
    std::optional<Type> parent = g_.find(Lattice::Construction, e.parent.text);
    if (!parent) return;
    add_type(e.parent.span, e.parent.text, *parent, false);
    for (const ast::TokenConstraint& c : e.constraints) {
      chain(c.chain, *parent);
      value(c.value);
    }
  }

  const Project& p_;
  const Grammar& g_;
  std::vector<Occurrence>& out_;
};

bool before(const Occurrence& a, const Occurrence& b) {
  return std::tie(a.at.file.value, a.at.begin, a.at.end) <
         std::tie(b.at.file.value, b.at.begin, b.at.end);
}

}  // namespace

SymbolIndex index_symbols(const Project& project, const Grammar& grammar) {
  SymbolIndex index;
  Indexer(project, grammar, index.occurrences).run();
  std::stable_sort(index.occurrences.begin(), index.occurrences.end(), before);
  return index;
}

const Occurrence* occurrence_at(const SymbolIndex& index, FileId file, std::uint32_t offset) {
  const auto& occ = index.occurrences;
  // The first occurrence of the file ending at or after `offset`.
  auto it =
      std::lower_bound(occ.begin(), occ.end(), std::pair{file.value, offset},
                       [](const Occurrence& o, std::pair<std::uint32_t, std::uint32_t> k) {
                         return std::tie(o.at.file.value, o.at.end) < std::tie(k.first, k.second);
                       });
  for (; it != occ.end() && it->at.file == file && it->at.begin <= offset; ++it) {
    if (offset <= it->at.end) return &*it;
  }
  return nullptr;
}

std::vector<const Occurrence*> references_to(const SymbolIndex& index, const Occurrence& target) {
  std::vector<const Occurrence*> out;
  for (const Occurrence& o : index.occurrences) {
    if (o.same_target(target)) out.push_back(&o);
  }
  return out;
}

std::optional<Type> definition_at(const Project& project, const Grammar& grammar, FileId file,
                                  std::uint32_t offset) {
  const ast::Definition* best = nullptr;
  for (const ImportGroup& group : project.groups) {
    for (const ast::GrammarFile& f : group.files) {
      if (f.file != file) continue;
      for (const ast::Definition& def : f.definitions) {
        if (def.span.begin <= offset && (!best || def.span.begin >= best->span.begin)) best = &def;
      }
    }
  }
  if (!best) return std::nullopt;
  std::optional<Type> t = grammar.find(lattice_of(best->kind), best->name.text);
  if (t && definition_of(grammar, *t) != best) return std::nullopt;
  return t;
}

}  // namespace ecgc
