// Parents, subcase cycles and the reflexive-transitive closure of each lattice.
#include <algorithm>
#include <deque>

#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

std::vector<std::vector<std::uint32_t>*> parent_lists(Grammar& g, Lattice l) {
  std::vector<std::vector<std::uint32_t>*> out;
  switch (l) {
    case Lattice::Construction:
      for (auto& c : g.constructions)
        out.push_back(&c.parents);
      break;
    case Lattice::Ontology:
      for (auto& o : g.ontology)
        out.push_back(&o.parents);
      break;
    default: {
      auto& list = l == Lattice::Schema ? g.schemas : l == Lattice::Map ? g.maps : g.situations;
      for (auto& s : list)
        out.push_back(&s.parents);
    }
  }
  return out;
}

const ast::Definition* definition_of(const Grammar& g, Lattice l, std::uint32_t i) {
  switch (l) {
    case Lattice::Construction:
      return g.constructions[i].def;
    case Lattice::Schema:
      return g.schemas[i].def;
    case Lattice::Map:
      return g.maps[i].def;
    case Lattice::Situation:
      return g.situations[i].def;
    case Lattice::Ontology:
      return nullptr;
  }
  return nullptr;
}

void resolve_parents(ResolveContext& ctx, Lattice l) {
  Grammar& g = ctx.grammar;
  auto lists = parent_lists(g, l);
  for (std::uint32_t i = 0; i < lists.size(); ++i) {
    const ast::Definition* def = definition_of(g, l, i);
    for (const ast::Name& p : def->parents) {
      std::optional<Type> t = g.find(l, p.text);
      if (!t) {
        mark_incomplete(ctx, Type{l, i});
        report_missing(ctx, "undefined-type", p.span,
                       "parent '" + p.text + "' of " + std::string(lattice_name(l)) + " '" +
                           def->name.text + "' is not a defined " + std::string(lattice_name(l)),
                       p.text);
        continue;
      }
      if (t->index == i) {
        ctx.report("subcase-cycle", p.span, "'" + def->name.text + "' is a subcase of itself");
        continue;
      }
      if (std::find(lists[i]->begin(), lists[i]->end(), t->index) == lists[i]->end()) {
        lists[i]->push_back(t->index);
      }
    }
  }
}

Span name_span(const Grammar& g, Lattice l, std::uint32_t i) {
  if (l == Lattice::Ontology) return g.ontology[i].span;
  return definition_of(g, l, i)->name.span;
}

std::string_view type_name(const Grammar& g, Lattice l, std::uint32_t i) {
  return g.name(Type{l, i});
}

void set_cyclic(Grammar& g, Lattice l, std::uint32_t i) {
  switch (l) {
    case Lattice::Construction:
      g.constructions[i].cyclic = true;
      break;
    case Lattice::Schema:
      g.schemas[i].cyclic = true;
      break;
    case Lattice::Map:
      g.maps[i].cyclic = true;
      break;
    case Lattice::Situation:
      g.situations[i].cyclic = true;
      break;
    case Lattice::Ontology:
      break;
  }
}

// Reports each cycle among the nodes Kahn's algorithm could not order, once, naming it.
void report_cycles(ResolveContext& ctx, Lattice l, const std::vector<bool>& ordered) {
  Grammar& g = ctx.grammar;
  auto lists = parent_lists(g, l);
  std::vector<bool> reported(lists.size(), false);
  // Allocated once and reset along each path: per start node it made many cycles quadratic.
  std::vector<int> position(lists.size(), -1);
  std::vector<std::uint32_t> path;
  for (std::uint32_t start = 0; start < lists.size(); ++start) {
    if (ordered[start] || reported[start]) continue;
    for (std::uint32_t x : path)
      position[x] = -1;
    // Walk parents inside the unordered set until a node repeats: that closes a cycle. A node
    // seen on an earlier walk leads only to a cycle reported already.
    path.clear();
    std::uint32_t at = start;
    while (position[at] < 0 && !reported[at]) {
      position[at] = static_cast<int>(path.size());
      path.push_back(at);
      std::uint32_t next = at;
      for (std::uint32_t p : *lists[at]) {
        if (!ordered[p]) {
          next = p;
          break;
        }
      }
      if (next == at) break;
      at = next;
    }
    if (position[at] < 0 || at == path.back()) {
      for (std::uint32_t n : path)
        reported[n] = true;
      continue;
    }
    std::vector<std::uint32_t> cycle(path.begin() + position[at], path.end());
    bool already =
        std::any_of(cycle.begin(), cycle.end(), [&](std::uint32_t n) { return reported[n]; });
    for (std::uint32_t n : path)
      reported[n] = true;
    if (already) continue;
    std::string text;
    for (std::uint32_t n : cycle)
      text += std::string(type_name(g, l, n)) + " -> ";
    text += std::string(type_name(g, l, cycle.front()));
    for (std::uint32_t n : cycle)
      set_cyclic(g, l, n);
    ctx.report("subcase-cycle", name_span(g, l, cycle.front()),
               "subcase cycle: " + text + "; its members inherit nothing");
  }
}

}  // namespace

std::vector<std::uint32_t> close_lattice(ResolveContext& ctx, Lattice l) {
  Grammar& g = ctx.grammar;
  if (l != Lattice::Ontology) resolve_parents(ctx, l);
  auto lists = parent_lists(g, l);
  const auto n = static_cast<std::uint32_t>(lists.size());

  // Kahn's algorithm, parents before children, ties broken by definition order.
  std::vector<std::uint32_t> pending(n, 0);
  std::vector<std::vector<std::uint32_t>> children(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    pending[i] = static_cast<std::uint32_t>(lists[i]->size());
    for (std::uint32_t p : *lists[i])
      children[p].push_back(i);
  }
  std::deque<std::uint32_t> ready;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (pending[i] == 0) ready.push_back(i);
  }
  std::vector<std::uint32_t> order;
  std::vector<bool> ordered(n, false);
  while (!ready.empty()) {
    std::uint32_t i = ready.front();
    ready.pop_front();
    order.push_back(i);
    ordered[i] = true;
    for (std::uint32_t c : children[i]) {
      if (--pending[c] == 0) ready.push_back(c);
    }
  }
  if (order.size() < n) report_cycles(ctx, l, ordered);

  // Ancestors: in topological order each type's set is its parents' sets plus itself, one
  // pass of word-wide unions (a search per type was quadratic in the depth of a hierarchy).
  // Members of cycles, which Kahn's algorithm leaves out, get theirs by search.
  auto& anc = g.ancestors[static_cast<int>(l)];
  anc.assign(n, TypeSet{});
  for (std::uint32_t i : order) {
    TypeSet& mine = anc[i];
    mine.insert(i);
    for (std::uint32_t p : *lists[i]) {
      const TypeSet& up = anc[p];
      if (up.bits.size() > mine.bits.size()) mine.bits.resize(up.bits.size(), 0);
      for (std::size_t w = 0; w < up.bits.size(); ++w)
        mine.bits[w] |= up.bits[w];
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (ordered[i]) continue;
    std::vector<std::uint32_t> stack{i};
    while (!stack.empty()) {
      std::uint32_t x = stack.back();
      stack.pop_back();
      if (anc[i].contains(x)) continue;
      anc[i].insert(x);
      for (std::uint32_t p : *lists[x])
        stack.push_back(p);
    }
  }
  return order;
}

}  // namespace ecgc::detail
