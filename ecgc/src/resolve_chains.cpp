// Slot chains and constraint checks (ecg-language.md sections 4.3, 4.4, 4.7; checks K1-K6,
// A9-A12). Each constraint is checked once, in the definition whose text holds it.
#include <algorithm>
#include <bit>

#include "ecgc/suggest.hpp"
#include "resolve_internal.hpp"

namespace ecgc {

std::optional<Step> find_step(const Grammar& g, Type context, std::string_view name) {
  auto from_roles = [&](const std::vector<RoleInfo>& roles) -> std::optional<Step> {
    for (const RoleInfo& r : roles) {
      if (r.name == name) return Step{r.kind, r.type};
    }
    return std::nullopt;
  };
  switch (context.lattice) {
    case Lattice::Schema:
      return from_roles(g.schemas[context.index].roles);
    case Lattice::Map:
      return from_roles(g.maps[context.index].roles);
    case Lattice::Situation:
      return from_roles(g.situations[context.index].roles);
    case Lattice::Ontology:
      return std::nullopt;
    case Lattice::Construction:
      break;
  }
  const ConstructionInfo& c = g.constructions[context.index];
  if (name == "m") return Step{RoleInfo::Kind::Pole, c.meaning_type};
  if (name == "f") return Step{RoleInfo::Kind::Pole, c.form_type};
  for (const ConstituentInfo& k : c.constituents) {
    if (k.name == name) {
      std::optional<Type> t;
      if (k.type != kNoIndex) t = Type{Lattice::Construction, k.type};
      return Step{RoleInfo::Kind::Constituent, t};
    }
  }
  if (c.constructional_type && c.constructional_type->lattice == Lattice::Schema) {
    if (auto s = from_roles(g.schemas[c.constructional_type->index].roles)) {
      s->kind = RoleInfo::Kind::Feature;
      return s;
    }
  }
  if (auto s = from_roles(c.evokes)) return s;
  if (name == "DS" && g.discourse_segment != kNoIndex) {
    return Step{RoleInfo::Kind::Discourse, Type{Lattice::Schema, g.discourse_segment}};
  }
  return std::nullopt;
}

std::vector<std::string> step_names(const Grammar& g, Type context) {
  std::vector<std::string> out;
  auto add_roles = [&](const std::vector<RoleInfo>& roles) {
    for (const RoleInfo& r : roles)
      out.push_back(r.name);
  };
  switch (context.lattice) {
    case Lattice::Schema:
      add_roles(g.schemas[context.index].roles);
      break;
    case Lattice::Map:
      add_roles(g.maps[context.index].roles);
      break;
    case Lattice::Situation:
      add_roles(g.situations[context.index].roles);
      break;
    case Lattice::Ontology:
      break;
    case Lattice::Construction: {
      const ConstructionInfo& c = g.constructions[context.index];
      out.push_back("m");
      out.push_back("f");
      for (const ConstituentInfo& k : c.constituents)
        out.push_back(k.name);
      if (c.constructional_type && c.constructional_type->lattice == Lattice::Schema) {
        add_roles(g.schemas[c.constructional_type->index].roles);
      }
      add_roles(c.evokes);
      if (g.discourse_segment != kNoIndex) out.push_back("DS");
    }
  }
  return out;
}

ChainResolution resolve_chain(const Grammar& g, Type context,
                              const std::vector<std::string>& parts) {
  ChainResolution r;
  std::optional<Type> current = context;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::optional<Step> step;
    if (current && current->valid()) step = find_step(g, *current, parts[i]);
    if (!step) {
      r.failed_step = i;
      r.failed_in = current;
      return r;
    }
    current = step->type;
  }
  r.ok = true;
  r.type = current;
  return r;
}

namespace detail {
namespace {

std::string suggestion(const std::vector<std::string>& names, std::string_view wrong) {
  std::string best = nearest_name(wrong, std::span<const std::string>(names));
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string type_text(const Grammar& g, const std::optional<Type>& t) {
  if (!t) return "untyped";
  std::string name(g.name(*t));
  if (t->lattice == Lattice::Ontology) return "@" + name;
  return std::string(lattice_name(t->lattice)) + " " + name;
}

// The span of part `index` of a chain written without blanks.
Span part_span(const ast::SlotChain& chain, std::size_t index) {
  std::uint32_t offset = chain.span.begin;
  for (std::size_t i = 0; i < index && i < chain.parts.size(); ++i) {
    offset += static_cast<std::uint32_t>(chain.parts[i].size() + 1);
  }
  std::uint32_t len =
      index < chain.parts.size() ? static_cast<std::uint32_t>(chain.parts[index].size()) : 0;
  if (offset + len > chain.span.end) return chain.span;  // written with blanks: whole chain
  return Span{chain.span.file, offset, offset + len};
}

struct Site {
  Type context;
  std::string owner;
};

// Whether construction `c` or one above it declares, for the pole or feature block `step`
// enters, a type that did not resolve: an inherited type then stands in for the missing one.
bool pole_type_missing(const ResolveContext& ctx, Type c, const Step& step, std::string_view name) {
  bool pole = step.kind == RoleInfo::Kind::Pole || step.kind == RoleInfo::Kind::Feature;
  if (!pole || c.lattice != Lattice::Construction || !incomplete(ctx, c)) return false;
  const Grammar& g = ctx.grammar;
  auto missing = [&](std::uint32_t i) {
    const ast::Definition& d = *g.constructions[i].def;
    const ast::Block& b = step.kind == RoleInfo::Kind::Feature ? d.constructional
                          : name == "f"                        ? d.form
                                                               : d.meaning;
    return b.type && !b.type->ontology && !g.find(Lattice::Schema, b.type->name);
  };
  const auto& ancestors = g.ancestors[static_cast<int>(Lattice::Construction)];
  if (c.index >= ancestors.size()) return missing(c.index);
  const TypeSet& up = ancestors[c.index];
  for (std::size_t w = 0; w < up.bits.size(); ++w) {
    for (std::uint64_t bits = up.bits[w]; bits != 0; bits &= bits - 1) {
      auto i = static_cast<std::uint32_t>(w * 64 + static_cast<unsigned>(std::countr_zero(bits)));
      if (missing(i)) return true;
    }
  }
  return false;
}

// Whether a chain that failed at `failed_step` failed because of a name that did not resolve
// (reported already): the type searched has an unresolved name (a missing parent may have
// brought the role), or the previous step is untyped inside such a type (its declared type
// may be the missing one), or the chain went through a pole or feature block whose declared
// type did not resolve.
bool walks_incomplete(const ResolveContext& ctx, Type context,
                      const std::vector<std::string>& parts, std::size_t failed_step) {
  std::optional<Type> before, current = context;
  for (std::size_t i = 0; i < failed_step && current && current->valid(); ++i) {
    std::optional<Step> step = find_step(ctx.grammar, *current, parts[i]);
    if (!step) return false;
    if (pole_type_missing(ctx, *current, *step, parts[i])) return true;
    before = current;
    current = step->type;
  }
  if (current && current->valid()) return incomplete(ctx, *current);
  return before && before->valid() && incomplete(ctx, *before);
}

// Resolves one side of a constraint, reporting an unknown role at the exact step.
bool check_chain(ResolveContext& ctx, const Site& site, const ast::SlotChain& chain,
                 const std::vector<std::string>& parts, std::optional<Type>& type) {
  const Grammar& g = ctx.grammar;
  ChainResolution r = resolve_chain(g, site.context, parts);
  if (r.ok) {
    type = r.type;
    return true;
  }
  if (walks_incomplete(ctx, site.context, parts, r.failed_step)) return false;
  std::size_t shift = chain.parts.size() - parts.size();  // a stripped `self`
  Span at = part_span(chain, r.failed_step + shift);
  const std::string& name = parts[r.failed_step];
  std::string where;
  if (r.failed_step == 0) {
    where = "'" + site.owner + "' has no role, constituent or pole named '" + name + "'";
  } else if (!r.failed_in || !r.failed_in->valid()) {
    where = "'" + parts[r.failed_step - 1] + "' is untyped, so the chain cannot continue to '" +
            name + "'";
  } else if (r.failed_in->lattice == Lattice::Ontology) {
    where = "'" + parts[r.failed_step - 1] + "' holds an ontology type (" +
            type_text(g, r.failed_in) + "), which has no roles";
  } else {
    where = type_text(g, r.failed_in) + " has no role '" + name + "'";
  }
  std::vector<std::string> names;
  if (r.failed_in && r.failed_in->valid()) names = step_names(g, *r.failed_in);
  ctx.report("unknown-role", at,
             "in '" + site.owner + "', slot chain '" + chain.text() + "': " + where +
                 suggestion(names, name));
  return false;
}

void check_identify(ResolveContext& ctx, const Site& site, const ConstraintInfo& k,
                    const std::optional<Type>& a, const std::optional<Type>& b) {
  const Grammar& g = ctx.grammar;
  if (!a || !b || !a->valid() || !b->valid()) return;
  if (g.comparable(*a, *b)) return;
  const ast::Constraint& c = *k.source;
  std::string why = a->lattice != b->lattice ? "types from different lattices"
                                             : "types neither of which is below the other";
  ctx.report("type-clash-in-binding", c.span,
             "in '" + site.owner + "', '" + c.lhs.text() + " <--> " + c.rhs->text() + "' binds " +
                 why + ": " + type_text(g, a) + " and " + type_text(g, b));
}

void check_value(ResolveContext& ctx, const Site& site, const ConstraintInfo& k,
                 const std::optional<Type>& target) {
  const Grammar& g = ctx.grammar;
  const ast::Constraint& c = *k.source;
  const ast::Value& v = *c.value;
  switch (k.value_kind) {
    case ConstraintInfo::ValueKind::Invalid: {
      if (v.kind == ast::Value::Kind::Ontology) {
        ctx.report("unknown-ontology-type", v.span,
                   "'@" + v.text + "' is not a type of the ontology" +
                       suggestion(
                           [&] {
                             std::vector<std::string> all;
                             for (const auto& o : g.ontology)
                               all.push_back(o.name);
                             return all;
                           }(),
                           v.text));
      } else if (v.kind == ast::Value::Kind::Name && g.find(Lattice::Construction, v.text)) {
        ctx.report("bad-filler", v.span,
                   "'" + v.text + "' is a construction; a bare filler must name a schema");
      } else if (v.kind == ast::Value::Kind::Name && g.find(Lattice::Ontology, v.text)) {
        ctx.report("bad-filler", v.span,
                   "'" + v.text + "' is an ontology type; write '@" + v.text + "'");
      } else if (v.kind == ast::Value::Kind::Name && ctx.all_definitions.contains(v.text)) {
        report_missing(ctx, "bad-filler", v.span,
                       "'" + v.text + "' names no schema of the selected packages", v.text);
      } else {
        ctx.report("assign-from-chain", v.span,
                   "the right side of '<--' must be a value (@type, \"string\" or a schema "
                   "name); '" +
                       v.text + "' is " +
                       (v.kind == ast::Value::Kind::Chain ? "a slot chain" : "no type") +
                       ", which the ICSI analyzer crashes on; to bind two slots write '<-->'");
      }
      return;
    }
    case ConstraintInfo::ValueKind::Ontology:
    case ConstraintInfo::ValueKind::SchemaName: {
      if (!target || !target->valid() || !k.value_type) return;
      bool clash = target->lattice != k.value_type->lattice ||
                   (target->lattice == Lattice::Ontology && !g.comparable(*target, *k.value_type));
      if (!clash) return;
      ctx.report("assign-type-mismatch", v.span,
                 "in '" + site.owner + "', '" + c.lhs.text() + "' is declared " +
                     type_text(g, target) + " but is given " + type_text(g, k.value_type) +
                     "; the value replaces the declared type");
      return;
    }
    case ConstraintInfo::ValueKind::String:
      // A9, A10: the ICSI reader accepts these, its analyzer refuses them at start-up.
      if (c.op == ast::ConstraintOp::Negate || c.op == ast::ConstraintOp::Unidirectional) {
        bool negate = c.op == ast::ConstraintOp::Negate;
        ctx.report("bad-filler", v.span,
                   std::string("'") + (negate ? "#" : "<=") + "' takes an @type, not the string " +
                       v.text +
                       (negate ? "; the ICSI analyzer rejects a negated string"
                               : "; the ICSI analyzer requires an ontology type here"));
      }
      return;
    default:
      return;
  }
}

void check_order(ResolveContext& ctx, const Site& site, const ConstraintInfo& k) {
  const Grammar& g = ctx.grammar;
  const ast::Constraint& c = *k.source;
  if (k.block != BlockKind::Form || site.context.lattice != Lattice::Construction) {
    ctx.report("order-outside-form", c.span,
               "'" + std::string(c.op == ast::ConstraintOp::Before ? "before" : "meets") +
                   "' orders constituents and belongs in a form block");
    return;
  }
  const ConstructionInfo& cx = g.constructions[site.context.index];
  for (const ast::SlotChain* chain : {&c.lhs, &*c.rhs}) {
    std::vector<std::string> parts = strip_self(chain->parts);
    bool is_constituent =
        !parts.empty() && std::any_of(cx.constituents.begin(), cx.constituents.end(),
                                      [&](const ConstituentInfo& x) { return x.name == parts[0]; });
    if (!is_constituent && !incomplete(ctx, site.context)) {
      ctx.report("form-constraint-on-non-constituent", chain->span,
                 "'" + chain->text() + "' in an order constraint of '" + cx.name +
                     "' does not start with a constituent of it");
    }
  }
}

void check_one(ResolveContext& ctx, const Site& site, const ConstraintInfo& k) {
  const ast::Constraint& c = *k.source;
  if (c.op == ast::ConstraintOp::Before || c.op == ast::ConstraintOp::Meets) {
    check_order(ctx, site, k);
    return;
  }
  std::optional<Type> lhs_type;
  if (!check_chain(ctx, site, c.lhs, k.lhs, lhs_type)) return;
  if (c.op == ast::ConstraintOp::Identify) {
    std::optional<Type> rhs_type;
    if (!check_chain(ctx, site, *c.rhs, k.rhs, rhs_type)) return;
    check_identify(ctx, site, k, lhs_type, rhs_type);
    return;
  }
  check_value(ctx, site, k, lhs_type);
}

void check_definition(ResolveContext& ctx, const Site& site, std::uint32_t index,
                      const std::vector<ConstraintInfo>& constraints) {
  for (const ConstraintInfo& k : constraints) {
    if (k.written_in == index) check_one(ctx, site, k);
  }
}

}  // namespace

void check_constraints(ResolveContext& ctx) {
  const Grammar& g = ctx.grammar;
  for (Lattice l : {Lattice::Schema, Lattice::Map, Lattice::Situation}) {
    const auto& list = l == Lattice::Schema ? g.schemas : l == Lattice::Map ? g.maps : g.situations;
    for (std::uint32_t i = 0; i < list.size(); ++i) {
      if (list[i].def->damaged) continue;
      check_definition(ctx, Site{Type{l, i}, list[i].name}, i, list[i].constraints);
    }
  }
  for (std::uint32_t i = 0; i < g.constructions.size(); ++i) {
    const ConstructionInfo& c = g.constructions[i];
    if (c.def->damaged) continue;
    check_definition(ctx, Site{Type{Lattice::Construction, i}, c.name}, i, c.constraints);
  }
}

bool incomplete(const ResolveContext& ctx, Type t) {
  const TypeSet& marked = ctx.incomplete[static_cast<int>(t.lattice)];
  if (marked.bits.empty() || !t.valid()) return false;
  const auto& ancestors = ctx.grammar.ancestors[static_cast<int>(t.lattice)];
  if (t.index >= ancestors.size()) return marked.contains(t.index);
  const TypeSet& up = ancestors[t.index];
  for (std::size_t w = 0; w < up.bits.size() && w < marked.bits.size(); ++w) {
    if ((up.bits[w] & marked.bits[w]) != 0) return true;
  }
  return false;
}

std::optional<Type> resolve_type_name(ResolveContext& ctx, const ast::TypeRef& ref, Lattice home,
                                      std::string_view what) {
  const Grammar& g = ctx.grammar;
  if (ref.ontology) {
    if (auto t = g.find(Lattice::Ontology, ref.name)) return t;
    if (ontology_unchecked(ctx)) return std::nullopt;
    mark_incomplete(ctx);
    ctx.report("unknown-ontology-type", ref.span,
               std::string(what) + " '@" + ref.name + "' is not a type of the ontology");
    return std::nullopt;
  }
  if (auto t = g.find(home, ref.name)) return t;
  // Maps and situations are dropped at loading (map-or-situation-dropped), so outside `home`
  // a name can only be a schema (section 4.2, rule 3): C6 cannot arise.
  if (auto t = g.find(Lattice::Schema, ref.name)) return t;
  mark_incomplete(ctx);
  report_missing(ctx, "undefined-type", ref.span,
                 std::string(what) + " '" + ref.name + "' is not a defined " +
                     (home == Lattice::Construction ? "construction" : "schema") +
                     (g.find(Lattice::Ontology, ref.name)
                          ? " (an ontology type of that name exists: write '@" + ref.name + "')"
                          : ""),
                 ref.name);
  return std::nullopt;
}

}  // namespace detail
}  // namespace ecgc
