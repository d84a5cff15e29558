// Whole-grammar checks after resolution: the names the analyzer relies on (ROOT,
// UNKNOWN-ITEM, GeneralTypeCxn), lexical and phrasal well-formedness (A3-A6, A12b, K7),
// assignments that silently lose (section 4.7, 4.8), declarations that do nothing and
// constructions no analysis can contain.
#include <algorithm>
#include <functional>
#include <map>

#include "construe/table_format.hpp"
#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

Span project_span(const ResolveContext& ctx) {
  if (!ctx.project.package_name_spans.empty()) return ctx.project.package_name_spans.front();
  if (ctx.project.prefs) return Span{ctx.project.prefs->file, 0, 0};
  for (const ImportGroup& g : ctx.project.groups) {
    for (const ast::GrammarFile& f : g.files)
      return Span{f.file, 0, 0};
  }
  return Span{};
}

// Where a construction named ROOT exists but is not selected: its package, and why that
// package is out of the grammar (the note on the error gives the place).
std::string root_unreachable_reason(const ResolveContext& ctx) {
  auto range = ctx.all_definitions.equal_range("ROOT");
  for (auto it = range.first; it != range.second; ++it) {
    const ast::Definition& def = *it->second.def;
    if (def.kind != ast::DefinitionKind::Construction) continue;
    const std::string& p = def.package;
    if (ctx.unreached_packages.contains(p)) {
      return ": ROOT is in package '" + p +
             "', which the ICSI loader's import passes do not "
             "reach";
    }
    if (ctx.unselected_packages.contains(p)) {
      auto imp = ctx.importers.find(p);
      std::string importers;
      if (imp != ctx.importers.end()) {
        for (const std::string& q : imp->second)
          importers += (importers.empty() ? "'" : ", '") + q + "'";
      }
      return ": ROOT is in package '" + p + "', which no PACKAGE_NAME entry names" +
             (importers.empty()
                  ? std::string(" and no package imports")
                  : " and whose importers (" + importers + ") are not selected either");
    }
  }
  return "";
}

void check_required_names(ResolveContext& ctx) {
  const Grammar& g = ctx.grammar;
  if (g.root == kNoIndex) {
    auto& d = ctx.report("missing-root", project_span(ctx),
                         "the selected packages define no construction named ROOT, where every "
                         "analysis starts" +
                             root_unreachable_reason(ctx) +
                             "; the ICSI analyzer refuses such a grammar (\"Grammar missing a root "
                             "construction definition of type ROOT\")");
    add_where_defined_note(ctx, d, "ROOT");
  } else if (g.constructions[g.root].constituents.empty()) {
    ctx.report("root-without-constituent", g.constructions[g.root].def->name.span,
               "ROOT has no constituent; analyses attach to its first constituent (the ICSI "
               "analyzer crashes here)");
  }
  bool has_lexicon = !g.tokens.empty();
  if (g.unknown_word == kNoIndex && (has_lexicon || !g.constructions.empty())) {
    auto& d = ctx.report("missing-unknown-word", project_span(ctx),
                         "no lexical construction has orth \"UNKNOWN-ITEM\": words that are "
                         "not an orth of the grammar then fail (ICSI: undefined lexeme "
                         "\"UNKNOWN-ITEM\")");
    add_where_defined_note(ctx, d, "UnknownWord");
  }
  if (g.general_type_cxn == kNoIndex && has_lexicon) {
    ctx.report("missing-general-type-cxn", project_span(ctx),
               "no construction named GeneralTypeCxn: token parent types then show up as "
               "words of their own");
  }
}

void check_lexical(ResolveContext& ctx, std::uint32_t index, const ConstructionInfo& c) {
  // A construction with an undefined parent may lack the orth or constituents it would bring.
  if (c.lexical() && !c.orth && !c.cyclic && !incomplete(ctx, Type{Lattice::Construction, index})) {
    ctx.report("lexical-without-orth", c.def->name.span,
               "construction '" + c.name +
                   "' has no constituents and no orth (self.f.orth "
                   "<-- \"word\"): it is neither a word nor a phrase; make it general or give it "
                   "an orth");
  }
}

void check_extraposed(ResolveContext& ctx, const ConstructionInfo& c) {
  const ConstituentInfo* first = nullptr;
  for (const ConstituentInfo& k : c.constituents) {
    if (k.marker != ast::ConstituentMarker::Extraposed) continue;
    if (!first) {
      first = &k;
      continue;
    }
    auto& d = ctx.report("two-extraposed", k.span,
                         "construction '" + c.name + "' has two extraposed constituents ('" +
                             first->name + "' and '" + k.name + "'); at most one is allowed");
    d.notes.push_back({first->span, "the first one"});
  }
}

std::size_t constituent_index(const ConstructionInfo& c, const std::vector<std::string>& chain) {
  if (chain.empty()) return kNoIndex;
  for (std::size_t i = 0; i < c.constituents.size(); ++i) {
    if (c.constituents[i].name == chain.front()) return i;
  }
  return kNoIndex;
}

// A4-A6 for one phrasal construction: only before/meets in its form block, no constituent
// twice on one side of `meets`, and no ordering cycle.
void check_order(ResolveContext& ctx, std::uint32_t index, const ConstructionInfo& c) {
  if (!c.phrasal() || c.cyclic) return;
  const std::size_t n = c.constituents.size();
  std::vector<std::vector<std::size_t>> after(n);
  std::vector<const ConstraintInfo*> meets_left(n, nullptr), meets_right(n, nullptr);
  for (const ConstraintInfo& k : c.constraints) {
    if (k.block != BlockKind::Form || k.source->ignored) continue;
    ast::ConstraintOp op = k.source->op;
    if (op != ast::ConstraintOp::Before && op != ast::ConstraintOp::Meets) {
      auto& d = ctx.report("non-order-in-phrasal-form",
                           k.written_in == index ? k.source->span : c.def->name.span,
                           "the form block of phrasal construction '" + c.name +
                               "' may only order constituents (before, meets); '" +
                               k.source->lhs.text() + "' ... is not an order constraint");
      if (k.written_in != index) d.notes.push_back({k.source->span, "inherited from here"});
      continue;
    }
    std::size_t a = constituent_index(c, k.lhs), b = constituent_index(c, k.rhs);
    if (a == kNoIndex || b == kNoIndex) continue;  // reported where written
    after[a].push_back(b);
    if (op != ast::ConstraintOp::Meets) continue;
    for (auto [slot, side] :
         {std::pair{&meets_left[a], "left"}, std::pair{&meets_right[b], "right"}}) {
      if (*slot && (*slot)->source != k.source &&
          (k.written_in == index || (*slot)->written_in == index)) {
        std::size_t who = std::string_view(side) == "left" ? a : b;
        auto& d = ctx.report("competing-meets", k.source->span,
                             "constituent '" + c.constituents[who].name + "' of '" + c.name +
                                 "' is on the " + side + " of two 'meets' constraints");
        d.notes.push_back({(*slot)->source->span, "the other one"});
      }
      if (!*slot) *slot = &k;
    }
  }
  // A cycle in the order graph (depth-first search with colours).
  std::vector<int> colour(n, 0);
  std::vector<std::size_t> stack;
  std::function<bool(std::size_t)> visit = [&](std::size_t v) {
    colour[v] = 1;
    stack.push_back(v);
    for (std::size_t w : after[v]) {
      if (colour[w] == 1) {
        std::string text;
        auto from = std::find(stack.begin(), stack.end(), w);
        for (auto it = from; it != stack.end(); ++it)
          text += c.constituents[*it].name + " < ";
        text += c.constituents[w].name;
        ctx.report("order-cycle", c.def->name.span,
                   "the order constraints of '" + c.name + "' form a cycle: " + text);
        return true;
      }
      if (colour[w] == 0 && visit(w)) return true;
    }
    stack.pop_back();
    colour[v] = 2;
    return false;
  };
  for (std::size_t v = 0; v < n; ++v) {
    if (colour[v] == 0 && visit(v)) break;
  }
}

void check_unreachable(ResolveContext& ctx, const ConstructionInfo& c) {
  for (const ast::Evoke& e : c.def->constructional.evokes) {
    ctx.report("unreachable-declaration", e.span,
               "'evokes' in a constructional block is accepted but can never be addressed; "
               "move it to the meaning block");
  }
  for (const ast::Role& r : c.def->meaning.roles) {
    ctx.report("unreachable-declaration", r.span,
               "a 'roles' list in a meaning block is accepted but its roles can never be "
               "addressed; declare them in the meaning schema");
  }
}

std::string chain_key(const std::vector<std::string>& parts) {
  std::string s;
  for (const std::string& p : parts)
    s += p + ".";
  return s;
}

bool is_type_value(const ConstraintInfo& k) {
  return k.value_kind == ConstraintInfo::ValueKind::Ontology ||
         k.value_kind == ConstraintInfo::ValueKind::SchemaName;
}

// Whether applying `later` after `earlier` to one slot loses information: two different
// strings, two incompatible types, or a type replaced by a more general one. A type and a
// string set different facets of a slot and do not conflict; narrowing a type is the point.
bool assignment_loses(const Grammar& g, const ConstraintInfo& earlier,
                      const ConstraintInfo& later) {
  if (earlier.value_text == later.value_text) return false;
  bool et = is_type_value(earlier), lt = is_type_value(later);
  if (et != lt) return false;
  if (!et) return true;
  if (!earlier.value_type || !later.value_type) return false;
  return !g.subtype(*later.value_type, *earlier.value_type);
}

bool holds(const std::vector<ConstraintInfo>& list, const ast::Constraint* c) {
  return std::any_of(list.begin(), list.end(),
                     [&](const ConstraintInfo& k) { return k.source == c; });
}

// Two different values for one slot: the ICSI analyzer applies both and the last one wins.
template <class Info, class ParentList>
void check_assignments(ResolveContext& ctx, std::uint32_t index, const Info& def_info,
                       const ParentList& parents, const std::vector<ConstraintInfo>& list) {
  std::map<std::string, std::vector<const ConstraintInfo*>> by_slot;
  for (const ConstraintInfo& k : list) {
    if (k.source->op != ast::ConstraintOp::Assign || k.source->ignored) continue;
    by_slot[chain_key(k.lhs)].push_back(&k);
  }
  for (const auto& [slot, ks] : by_slot) {
    for (std::size_t i = 0; i < ks.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const ConstraintInfo& a = *ks[j];  // applied first
        const ConstraintInfo& b = *ks[i];  // applied later: its value is the one that stays
        if (!assignment_loses(ctx.grammar, a, b)) continue;
        bool a_local = a.written_in == index, b_local = b.written_in == index;
        const ConstraintInfo& here = b_local ? b : a;
        const ConstraintInfo& other = b_local ? a : b;
        if (!a_local && !b_local) {
          // Both inherited: report only where two parents first bring them together.
          bool joined_before = std::any_of(parents.begin(), parents.end(), [&](auto p) {
            return holds(p->constraints, a.source) && holds(p->constraints, b.source);
          });
          if (joined_before) continue;
        }
        bool textual_miss =
            a_local != b_local && here.source->lhs.text() != other.source->lhs.text();
        Span at = (a_local || b_local) ? here.source->span : def_info.def->name.span;
        if (textual_miss) {
          auto& d = ctx.report(
              "ineffective-override", at,
              "'" + here.source->lhs.text() + "' does not override the inherited '" +
                  other.source->lhs.text() + " <-- " + other.value_text +
                  "': overrides match chains textually, so both apply and the inherited " +
                  "value wins; write the chain as the parent does");
          d.notes.push_back({other.source->span, "inherited constraint"});
        } else {
          auto& d = ctx.report("double-assignment", at,
                               "slot '" + here.source->lhs.text() + "' of '" + def_info.name +
                                   "' is assigned both " + here.value_text + " and " +
                                   other.value_text + "; the one applied last silently wins");
          d.notes.push_back({other.source->span, "the other assignment"});
        }
      }
    }
  }
}

// The constructions an analysis can contain: ROOT, the UNKNOWN-ITEM fallback, and whatever
// is below a constituent type (of any construction) or a token parent (section 11.1, 11.2).
// Marks the types that admit their subtypes; used_constructions() then walks the ancestors.
TypeSet admitting_types(const Grammar& g) {
  TypeSet admits;
  for (const ConstructionInfo& c : g.constructions) {
    for (const ConstituentInfo& k : c.constituents) {
      if (k.type != kNoIndex) admits.insert(k.type);
    }
  }
  for (const TokenInfo& t : g.tokens)
    admits.insert(t.parent);
  if (g.root != kNoIndex) admits.insert(g.root);
  if (g.unknown_word != kNoIndex) admits.insert(g.unknown_word);
  return admits;
}

bool admitted(const Grammar& g, std::uint32_t index, const TypeSet& admits) {
  const auto& ancestors = g.ancestors[static_cast<int>(Lattice::Construction)];
  if (index >= ancestors.size()) return admits.contains(index);
  const TypeSet& up = ancestors[index];
  for (std::size_t w = 0; w < up.bits.size() && w < admits.bits.size(); ++w) {
    if ((up.bits[w] & admits.bits[w]) != 0) return true;
  }
  return false;
}

// A concrete construction no analysis can contain: dead grammar, usually a constituent type
// or token parent that was renamed, or a subcase put under the wrong parent. Without ROOT
// nothing can be analysed at all, and missing-root says so once instead.
void check_unused(ResolveContext& ctx) {
  const Grammar& g = ctx.grammar;
  if (g.root == kNoIndex) return;
  TypeSet admits = admitting_types(g);
  for (std::uint32_t i = 0; i < g.constructions.size(); ++i) {
    const ConstructionInfo& c = g.constructions[i];
    if (c.general || c.morph || c.cyclic || c.def->damaged) continue;
    if (admitted(g, i, admits)) continue;
    ctx.report("unused-construction", c.def->name.span,
               "construction '" + c.name +
                   "' can never be part of an analysis: it is not "
                   "ROOT, no constituent type and no token parent is '" +
                   c.name +
                   "' or above "
                   "it, and it is not the UNKNOWN-ITEM fallback");
  }
}

}  // namespace

void check_grammar(ResolveContext& ctx) {
  const Grammar& g = ctx.grammar;
  // The names a whole grammar needs, and what it can use, mean nothing for one file checked
  // on its own (check-file): grammar files rarely hold ROOT.
  if (ctx.project.prefs) {
    check_required_names(ctx);
    check_unused(ctx);
  }
  for (std::uint32_t i = 0; i < g.constructions.size(); ++i) {
    const ConstructionInfo& c = g.constructions[i];
    if (c.def->damaged) continue;
    if (c.constituents.size() > construe::format::kMaxConstituents) {
      // The table orders constituents in 64-bit sets; lint says so as build does.
      ctx.report("too-many-constituents", c.def->name.span,
                 "construction '" + c.name + "' has " + std::to_string(c.constituents.size()) +
                     " constituents; the table orders at most " +
                     std::to_string(construe::format::kMaxConstituents));
      continue;
    }
    check_lexical(ctx, i, c);
    check_extraposed(ctx, c);
    check_order(ctx, i, c);
    check_unreachable(ctx, c);
    std::vector<const ConstructionInfo*> parents;
    for (std::uint32_t p : c.parents)
      parents.push_back(&g.constructions[p]);
    check_assignments(ctx, i, c, parents, c.constraints);
  }
  for (std::uint32_t i = 0; i < g.schemas.size(); ++i) {
    const SchemaInfo& s = g.schemas[i];
    if (s.def->damaged) continue;
    std::vector<const SchemaInfo*> parents;
    for (std::uint32_t p : s.parents)
      parents.push_back(&g.schemas[p]);
    check_assignments(ctx, i, s, parents, s.constraints);
  }
}

}  // namespace ecgc::detail
