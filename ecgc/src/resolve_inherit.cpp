// Inheritance (ecg-language.md sections 4.5 and 4.8): roles, constituents and evoked
// elements merged by name, constraints copied down with the textual override rule, pole
// types narrowed along the lattice.
#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

bool is_reserved(std::string_view name) {
  return name == "m" || name == "f";
}

std::string describe_type(const Grammar& g, const std::optional<Type>& t) {
  if (!t) return "untyped";
  std::string s(g.name(*t));
  return t->lattice == Lattice::Ontology ? "@" + s : s;
}

ConstraintInfo convert_constraint(ResolveContext& ctx, const ast::Constraint& c, BlockKind block,
                                  std::uint32_t written_in) {
  ConstraintInfo info;
  info.source = &c;
  info.block = block;
  info.written_in = written_in;
  info.lhs = strip_self(c.lhs.parts);
  if (c.rhs) info.rhs = strip_self(c.rhs->parts);
  if (!c.value) return info;
  const Grammar& g = ctx.grammar;
  info.value_text = c.value->text;
  switch (c.value->kind) {
    case ast::Value::Kind::Ontology:
      info.value_type = g.find(Lattice::Ontology, c.value->text);
      info.value_kind = info.value_type || ontology_unchecked(ctx)
                            ? ConstraintInfo::ValueKind::Ontology
                            : ConstraintInfo::ValueKind::Invalid;
      break;
    case ast::Value::Kind::String:
      info.value_kind = ConstraintInfo::ValueKind::String;
      break;
    case ast::Value::Kind::Name:
      for (Lattice l : {Lattice::Schema, Lattice::Map, Lattice::Situation}) {
        if (auto t = g.find(l, c.value->text)) {
          info.value_type = t;
          info.value_kind = ConstraintInfo::ValueKind::SchemaName;
          break;
        }
      }
      if (!info.value_type) info.value_kind = ConstraintInfo::ValueKind::Invalid;
      break;
    case ast::Value::Kind::Chain:
      info.value_kind = ConstraintInfo::ValueKind::Invalid;
      break;
  }
  return info;
}

void add_block_constraints(ResolveContext& ctx, std::vector<ConstraintInfo>& out,
                           const ast::Block& block, BlockKind kind, std::uint32_t written_in) {
  for (const ast::Constraint& c : block.constraints) {
    out.push_back(convert_constraint(ctx, c, kind, written_in));
  }
}

// What makes two constraints the same member of a definition's constraint set. As in the
// ICSI reader, whose constraints compare equal whatever their `ignore` flag, a subcase's
// `ignore c` keeps out an inherited `c`: its own copy comes first and is skipped.
std::string constraint_key(const ConstraintInfo& k) {
  const ast::Constraint& c = *k.source;
  std::string key{static_cast<char>('0' + static_cast<int>(k.block)),
                  static_cast<char>('0' + static_cast<int>(c.op))};
  key += c.lhs.text();
  key += '\n';
  if (c.rhs) key += c.rhs->text();
  key += '\n';
  if (c.value) key += c.value->text;
  return key;
}

// The slot a value constraint sets, as overriding compares it: block and chain text.
std::string override_key(const ConstraintInfo& k) {
  return std::string(1, static_cast<char>('0' + static_cast<int>(k.block))) + k.source->lhs.text();
}

// Copies the parent's constraints after the child's own, skipping those already present and
// value constraints the child overrides by writing the same chain (textually) in the same
// block. Hash sets keep it linear: definitions with many constraints made it quadratic.
void inherit_constraints(std::vector<ConstraintInfo>& mine, std::size_t own_count,
                         const std::vector<ConstraintInfo>& parent) {
  std::unordered_set<std::string> overrides, present;
  for (std::size_t i = 0; i < own_count; ++i) {
    if (mine[i].overridable()) overrides.insert(override_key(mine[i]));
  }
  for (const ConstraintInfo& m : mine)
    present.insert(constraint_key(m));
  for (const ConstraintInfo& c : parent) {
    if (c.overridable() && overrides.contains(override_key(c))) continue;
    if (present.insert(constraint_key(c)).second) mine.push_back(c);
  }
}

// Position of each name in a list of roles or constituents, kept up to date while merging.
using NameIndex = std::unordered_map<std::string, std::size_t>;

template <class T>
NameIndex index_by_name(const std::vector<T>& items) {
  NameIndex index;
  for (std::size_t i = 0; i < items.size(); ++i)
    index.try_emplace(items[i].name, i);
  return index;
}

struct MergeSite {
  std::string_view owner;  // the definition receiving the roles
  Span owner_span;
  std::string_view what;  // "role", "constituent", "evoked element"
};

// Merges an inherited role into `mine` by the rules of section 4.8. `local` holds the names
// written in the child itself.
void merge_role(ResolveContext& ctx, std::vector<RoleInfo>& mine, NameIndex& index,
                const RoleInfo& inherited, const std::set<std::string, std::less<>>& local,
                const MergeSite& site) {
  const Grammar& g = ctx.grammar;
  auto [at, fresh] = index.try_emplace(inherited.name, mine.size());
  if (fresh) {
    mine.push_back(inherited);
    return;
  }
  auto it = mine.begin() + static_cast<std::ptrdiff_t>(at->second);
  if (!inherited.type) return;
  if (!it->type) {
    *it = inherited;
    return;
  }
  Type mt = *it->type, pt = *inherited.type;
  bool is_local = local.contains(it->name);
  if (mt.lattice == pt.lattice && g.subtype(mt, pt)) return;
  if (mt.lattice == pt.lattice && g.subtype(pt, mt) && !is_local) {
    *it = inherited;
    return;
  }
  if (mt.lattice == pt.lattice && incomplete(ctx, mt)) return;  // see merge_constituent
  std::string problem = mt.lattice != pt.lattice ? "types from different lattices"
                        : g.subtype(pt, mt)      ? "a wider type than the inherited one"
                                                 : "incompatible types";
  auto& d =
      ctx.report("incompatible-role-override", is_local ? it->span : site.owner_span,
                 std::string(site.what) + " '" + it->name + "' of '" + std::string(site.owner) +
                     "' has " + problem + ": " + describe_type(g, it->type) + " here, " +
                     describe_type(g, inherited.type) + " inherited");
  d.notes.push_back({inherited.span, "inherited declaration"});
}

std::optional<Type> resolve_role_type(ResolveContext& ctx, const std::optional<ast::TypeRef>& t,
                                      Lattice home, std::string_view what) {
  if (!t) return std::nullopt;
  return resolve_type_name(ctx, *t, home, what);
}

void check_reserved(ResolveContext& ctx, const ast::Name& name, std::string_view what) {
  if (is_reserved(name.text)) {
    ctx.report("reserved-role-name", name.span,
               std::string(what) + " cannot be named '" + name.text +
                   "': 'm' and 'f' are the meaning and form poles");
  }
}

template <class T>
void check_unique(ResolveContext& ctx, const std::vector<T>& items, std::string_view what,
                  std::string_view owner) {
  std::unordered_map<std::string_view, std::size_t> first;
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto [it, fresh] = first.try_emplace(items[i].name, i);
    if (fresh) continue;
    auto& d = ctx.report("duplicate-definition", items[i].span,
                         std::string(what) + " '" + items[i].name + "' is declared twice in '" +
                             std::string(owner) + "'");
    d.notes.push_back({items[it->second].span, "first declaration"});
  }
}

std::vector<RoleInfo> own_evokes(ResolveContext& ctx, const ast::Block& block, Lattice home,
                                 std::uint32_t index) {
  std::vector<RoleInfo> out;
  for (const ast::Evoke& e : block.evokes) {
    check_reserved(ctx, e.as, "an evoked element");
    RoleInfo r;
    r.name = e.as.text;
    r.type = resolve_type_name(ctx, e.type, home, "evoked type");
    r.kind = RoleInfo::Kind::Evoked;
    r.span = e.as.span;
    r.declared_in = index;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::vector<std::string> strip_self(const std::vector<std::string>& parts) {
  auto is_self = [](const std::string& s) {
    return s.size() == 4 && (s[0] | 0x20) == 's' && (s[1] | 0x20) == 'e' && (s[2] | 0x20) == 'l' &&
           (s[3] | 0x20) == 'f';
  };
  if (!parts.empty() && is_self(parts.front())) {
    return std::vector<std::string>(parts.begin() + 1, parts.end());
  }
  return parts;
}

void inherit_schemas(ResolveContext& ctx, Lattice lattice,
                     const std::vector<std::uint32_t>& order) {
  Grammar& g = ctx.grammar;
  auto& list = lattice == Lattice::Schema ? g.schemas
               : lattice == Lattice::Map  ? g.maps
                                          : g.situations;
  for (std::uint32_t i : order) {
    ctx.resolving = Type{lattice, i};
    SchemaInfo& s = list[i];
    const ast::Block& body = s.def->body;
    std::vector<RoleInfo> roles = own_evokes(ctx, body, lattice, i);
    for (const ast::Role& r : body.roles) {
      check_reserved(ctx, r.name, "a role");
      RoleInfo info;
      info.name = r.name.text;
      info.type = resolve_role_type(ctx, r.type, lattice, "role type");
      info.span = r.name.span;
      info.declared_in = i;
      roles.push_back(std::move(info));
    }
    check_unique(ctx, roles, "role", s.name);
    std::vector<ConstraintInfo> constraints;
    add_block_constraints(ctx, constraints, body, BlockKind::Body, i);
    std::size_t own = constraints.size();
    std::set<std::string, std::less<>> local;
    for (const RoleInfo& r : roles)
      local.insert(r.name);
    MergeSite site{s.name, s.def->name.span, "role"};
    NameIndex role_index = index_by_name(roles);
    for (std::uint32_t p : s.parents) {
      if (s.cyclic) break;
      for (const RoleInfo& r : list[p].roles)
        merge_role(ctx, roles, role_index, r, local, site);
      inherit_constraints(constraints, own, list[p].constraints);
    }
    s.roles = std::move(roles);
    s.constraints = std::move(constraints);
  }
  ctx.resolving.reset();
}

namespace {

struct PoleCandidate {
  std::optional<Type> type;
  std::string from;  // definition name
};

// The most specific of the candidates, which must form a chain in one lattice.
std::optional<Type> effective_pole(ResolveContext& ctx, const std::vector<PoleCandidate>& cands,
                                   const ConstructionInfo& c, std::string_view pole) {
  const Grammar& g = ctx.grammar;
  std::optional<Type> best;
  std::string best_from;
  for (const PoleCandidate& k : cands) {
    if (!k.type) continue;
    if (!best) {
      best = k.type;
      best_from = k.from;
      continue;
    }
    if (best->lattice != k.type->lattice) {
      bool mix = best->lattice == Lattice::Ontology || k.type->lattice == Lattice::Ontology;
      ctx.report("inconsistent-pole-type", c.def->name.span,
                 "construction '" + c.name + "' " +
                     (mix ? "mixes grammar and ontology types" : "mixes lattices") + " for its " +
                     std::string(pole) + " pole: " + describe_type(g, best) + " (from " +
                     best_from + ") and " + describe_type(g, k.type) + " (from " + k.from + ")");
      continue;
    }
    if (g.subtype(*k.type, *best)) {
      best = k.type;
      best_from = k.from;
    } else if (!g.subtype(*best, *k.type)) {
      ctx.report("inconsistent-pole-type", c.def->name.span,
                 "construction '" + c.name + "' has no consistent type for its " +
                     std::string(pole) + " pole: " + describe_type(g, best) + " (from " +
                     best_from + ") and " + describe_type(g, k.type) + " (from " + k.from +
                     ") are not one below the other");
    }
  }
  return best;
}

std::vector<ConstituentInfo> own_constituents(ResolveContext& ctx, const ast::Block& block,
                                              std::uint32_t index) {
  const Grammar& g = ctx.grammar;
  std::vector<ConstituentInfo> out;
  for (const ast::Constituent& k : block.constituents) {
    check_reserved(ctx, k.name, "a constituent");
    ConstituentInfo info;
    info.name = k.name.text;
    info.marker = k.marker;
    info.probabilities = k.probabilities;
    info.span = k.name.span;
    info.declared_in = index;
    if (auto t = g.find(Lattice::Construction, k.type.text)) {
      info.type = t->index;
    } else {
      mark_incomplete(ctx, Type{Lattice::Construction, index});
      bool is_other = false;
      for (Lattice l : {Lattice::Schema, Lattice::Map, Lattice::Situation}) {
        is_other = is_other || g.find(l, k.type.text).has_value();
      }
      if (is_other) {
        ctx.report("constituent-not-construction", k.type.span,
                   "constituent '" + k.name.text + "' is typed by '" + k.type.text +
                       "', which is not a construction: no analysis could ever fill it");
      } else {
        report_missing(ctx, "undefined-type", k.type.span,
                       "constituent type '" + k.type.text + "' is not a defined construction",
                       k.type.text);
      }
    }
    out.push_back(std::move(info));
  }
  return out;
}

// Constituents merge like roles; their types are constructions.
void merge_constituent(ResolveContext& ctx, std::vector<ConstituentInfo>& mine, NameIndex& index,
                       const ConstituentInfo& inherited,
                       const std::set<std::string, std::less<>>& local, const MergeSite& site) {
  const Grammar& g = ctx.grammar;
  auto [at, fresh] = index.try_emplace(inherited.name, mine.size());
  if (fresh) {
    mine.push_back(inherited);
    return;
  }
  auto it = mine.begin() + static_cast<std::ptrdiff_t>(at->second);
  if (inherited.type == kNoIndex) return;
  if (it->type == kNoIndex) {
    *it = inherited;
    return;
  }
  Type mt{Lattice::Construction, it->type}, pt{Lattice::Construction, inherited.type};
  if (g.subtype(mt, pt)) return;
  if (g.subtype(pt, mt) && !local.contains(it->name)) {
    *it = inherited;
    return;
  }
  // A type with an undefined ancestor may be below the inherited one through the missing
  // parent: that parent's undefined-type error says it all.
  if (incomplete(ctx, mt)) return;
  bool is_local = local.contains(it->name);
  auto& d = ctx.report("incompatible-role-override", is_local ? it->span : site.owner_span,
                       "constituent '" + it->name + "' of '" + std::string(site.owner) +
                           "' is typed " + std::string(g.name(mt)) + " here and " +
                           std::string(g.name(pt)) + " inherited; " +
                           (g.subtype(pt, mt) ? "a subcase may narrow a constituent, not widen it"
                                              : "the two types are incompatible"));
  d.notes.push_back({inherited.span, "inherited declaration"});
}

void find_orth(ConstructionInfo& c, const Grammar& g) {
  auto pick = [&](const std::vector<ConstraintInfo>& list, BlockKind block) {
    for (const ConstraintInfo& k : list) {
      if (k.block != block || k.source->op != ast::ConstraintOp::Assign) continue;
      if (k.source->ignored) continue;
      if (k.source->lhs.text().find("orth") == std::string::npos) continue;
      if (k.value_kind != ConstraintInfo::ValueKind::String) continue;
      c.orth = k.value_text;
      c.orth_span = k.source->value->span;
      return true;
    }
    return false;
  };
  if (pick(c.constraints, BlockKind::Form)) return;
  if (c.form_type && c.form_type->lattice == Lattice::Schema) {
    pick(g.schemas[c.form_type->index].constraints, BlockKind::Body);
  }
}

}  // namespace

void inherit_constructions(ResolveContext& ctx, const std::vector<std::uint32_t>& order) {
  Grammar& g = ctx.grammar;
  for (std::uint32_t i : order) {
    ctx.resolving = Type{Lattice::Construction, i};
    ConstructionInfo& c = g.constructions[i];
    const ast::Definition& def = *c.def;
    auto own_pole = [&](const ast::Block& b, std::string_view what) -> std::optional<Type> {
      if (!b.type) return std::nullopt;
      return resolve_type_name(ctx, *b.type, Lattice::Schema, what);
    };
    std::vector<PoleCandidate> cons{{own_pole(def.constructional, "constructional type"), c.name}};
    std::vector<PoleCandidate> form{{own_pole(def.form, "form type"), c.name}};
    std::vector<PoleCandidate> mean{{own_pole(def.meaning, "meaning type"), c.name}};

    std::vector<ConstituentInfo> constituents = own_constituents(ctx, def.constructional, i);
    check_unique(ctx, constituents, "constituent", c.name);
    std::vector<RoleInfo> evokes = own_evokes(ctx, def.meaning, Lattice::Schema, i);
    std::vector<ConstraintInfo> constraints;
    add_block_constraints(ctx, constraints, def.constructional, BlockKind::Constructional, i);
    add_block_constraints(ctx, constraints, def.form, BlockKind::Form, i);
    add_block_constraints(ctx, constraints, def.meaning, BlockKind::Meaning, i);
    std::size_t own = constraints.size();
    std::set<std::string, std::less<>> local_constituents, local_evokes;
    for (const auto& k : constituents)
      local_constituents.insert(k.name);
    for (const auto& e : evokes)
      local_evokes.insert(e.name);
    MergeSite csite{c.name, def.name.span, "constituent"};
    MergeSite esite{c.name, def.name.span, "evoked element"};
    NameIndex constituent_index = index_by_name(constituents), evoke_index = index_by_name(evokes);

    for (std::uint32_t p : c.parents) {
      if (c.cyclic) break;
      const ConstructionInfo& parent = g.constructions[p];
      cons.push_back({parent.constructional_type, parent.name});
      form.push_back({parent.form_type, parent.name});
      mean.push_back({parent.meaning_type, parent.name});
      for (const auto& k : parent.constituents) {
        merge_constituent(ctx, constituents, constituent_index, k, local_constituents, csite);
      }
      for (const auto& e : parent.evokes)
        merge_role(ctx, evokes, evoke_index, e, local_evokes, esite);
      inherit_constraints(constraints, own, parent.constraints);
    }
    c.constructional_type = effective_pole(ctx, cons, c, "constructional");
    c.form_type = effective_pole(ctx, form, c, "form");
    c.meaning_type = effective_pole(ctx, mean, c, "meaning");
    c.constituents = std::move(constituents);
    c.evokes = std::move(evokes);
    c.constraints = std::move(constraints);
    if (c.lexical()) find_orth(c, g);
  }
  ctx.resolving.reset();
}

}  // namespace ecgc::detail
