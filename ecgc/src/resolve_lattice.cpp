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

// Ancestor sets of the types Kahn's algorithm could not order: the members of cycles and the
// types below them. Tarjan's algorithm (iterative: a cycle may be long) finishes each strongly
// connected component after every component its parents lie in, so each component's set is
// its members plus its members' parents' sets, shared by all members. A search per member
// was quadratic in the length of a cycle.
void close_cycles(const std::vector<std::vector<std::uint32_t>*>& lists,
                  const std::vector<bool>& ordered, std::vector<TypeSet>& anc) {
  const auto n = static_cast<std::uint32_t>(lists.size());
  constexpr std::uint32_t kUnvisited = 0xffffffffu;
  std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<std::uint32_t> members;                        // Tarjan's stack
  std::vector<std::pair<std::uint32_t, std::size_t>> calls;  // node, next parent to visit
  std::uint32_t next_index = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (ordered[root] || index[root] != kUnvisited) continue;
    calls.emplace_back(root, 0);
    while (!calls.empty()) {
      auto& [v, next] = calls.back();
      if (next == 0 && index[v] == kUnvisited) {
        index[v] = low[v] = next_index++;
        members.push_back(v);
        on_stack[v] = true;
      }
      const std::vector<std::uint32_t>& parents = *lists[v];
      if (next < parents.size()) {
        std::uint32_t p = parents[next++];
        if (ordered[p]) continue;
        if (index[p] == kUnvisited) {
          calls.emplace_back(p, 0);  // invalidates v and next: they are not used again here
        } else if (on_stack[p]) {
          low[v] = std::min(low[v], index[p]);
        }
        continue;
      }
      std::uint32_t done = v;
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
      if (low[done] != index[done]) continue;
      // `done` roots a component: its members are on the stack above it.
      std::size_t at = members.size();
      while (members[--at] != done) {
      }
      auto first = members.begin() + static_cast<std::ptrdiff_t>(at);
      TypeSet set;
      for (auto it = first; it != members.end(); ++it) {
        set.insert(*it);
        for (std::uint32_t p : *lists[*it]) {
          const TypeSet& up = anc[p];
          if (up.bits.size() > set.bits.size()) set.bits.resize(up.bits.size(), 0);
          for (std::size_t w = 0; w < up.bits.size(); ++w)
            set.bits[w] |= up.bits[w];
        }
      }
      for (auto it = first; it != members.end(); ++it) {
        on_stack[*it] = false;
        anc[*it] = set;
      }
      members.erase(first, members.end());
    }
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
  // Members of cycles (and what is below them), which Kahn's algorithm leaves out, get theirs
  // by strongly connected component.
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
  close_cycles(lists, ordered, anc);
  return order;
}

}  // namespace ecgc::detail
