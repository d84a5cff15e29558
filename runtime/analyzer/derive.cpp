// Stage two of the search: analyses drawn best-first from the packed chart (lazy k-best
// over its hypergraph), each one's feature structure unified on the way. A derivation
// whose unification fails is dropped and the next best is drawn, so every item's list of
// derivations holds only consistent ones, best first.
#include <algorithm>
#include <bit>

#include "search.hpp"

namespace construe::analysis {

Deriver::Deriver(const SearchContext& ctx, Chart& chart, AtomPool& atoms, DeriverMemory& memory)
    : ctx_(ctx),
      chart_(chart),
      atoms_(atoms),
      unifier_(memory.unifier),
      arena_(memory.arena),
      slots_(memory.slots),
      children_(memory.children),
      unifications0_(memory.unifier.unifications()),
      failures0_(memory.unifier.failures()) {
  arena_.clear();
  // Slots past this chart's items keep their lists' capacity for a later, larger chart:
  // shrinking would free them, and the partial cover's larger chart would allocate them anew.
  if (slots_.size() < chart.items.size()) slots_.resize(chart.items.size());
  for (std::size_t i = 0; i < chart.items.size(); ++i)
    slots_[i].clear();
  children_.clear();
}

void Deriver::start(std::uint32_t item) {
  Slot& slot = slots_[item];
  slot.started = true;
  for (std::uint32_t e = chart_.items[item].edges; e != kNone; e = chart_.edges[e].next) {
    push(slot, chart_.edges[e], e, 0, 0);
  }
}

double Deriver::estimate(const Edge& e, std::uint32_t r1, std::uint32_t r2) {
  auto bound = [&](std::uint32_t item, std::uint32_t r) {
    const Slot& s = slots_[item];
    if (r < s.list.size()) return s.list[r].score;
    if (!s.list.empty()) return s.list.back().score;  // later ranks score no better
    return chart_.items[item].inside;
  };
  double score = e.weight;
  if (e.kind != EdgeKind::Lexical) score += bound(e.tail1, r1);
  if (e.kind == EdgeKind::Extend) score += bound(e.tail2, r2);
  return score;
}

void Deriver::push(Slot& slot, const Edge& e, std::uint32_t e_index, std::uint32_t r1,
                   std::uint32_t r2) {
  slot.heap.push_back(Candidate{estimate(e, r1, r2), e_index, r1, r2});
  std::push_heap(slot.heap.begin(), slot.heap.end());
}

bool Deriver::build(const Edge& e, const Derivation* d1, const Derivation* d2, GraphRef& out) {
  return combine(e, d1 ? &d1->fs : nullptr, d2 ? &d2->fs : nullptr, true, out);
}

// One hyperedge's feature structure from its tails' structures `a` (the passive child of a
// Project, the open instance of an Extend or Complete) and `b` (the child of an Extend).
bool Deriver::combine(const Edge& e, const GraphRef* a, const GraphRef* b, bool restrict,
                      GraphRef& out) {
  const Table& t = ctx_.table;
  switch (e.kind) {
    case EdgeKind::Lexical: {
      const LexicalCandidate& c = chart_.candidates[e.tail1];
      Graph g = table_graph(t, c.nodes_begin, c.nodes_count);
      StringId atom = c.value_node != kNone ? atoms_.intern(c.value) : kNone;
      out = unifier_.copy(g, {}, arena_, c.value_node, atom);
      return true;
    }
    case EdgeKind::Project: {
      const format::ConstituentRecord& k = t.all_constituents()[e.constituent];
      const format::ConstructionRecord& owner = t.construction(k.construction);
      Graph parent = table_graph(t, owner.nodes_begin, owner.nodes_count);
      Graph child = arena_.view(*a);
      std::span<const StringId> drop =
          restrict ? ctx_.grammar.drop_for(e.constituent) : std::span<const StringId>();
      return k.slot_node != kNone && unifier_.unify(parent, k.slot_node, child, drop, arena_, out);
    }
    case EdgeKind::Extend: {
      const format::ConstituentRecord& k = t.all_constituents()[e.constituent];
      Graph parent = arena_.view(*a);
      std::uint32_t slot = follow(parent, 0, k.name);
      Graph child = arena_.view(*b);
      std::span<const StringId> drop =
          restrict ? ctx_.grammar.drop_for(e.constituent) : std::span<const StringId>();
      return slot != kNone && unifier_.unify(parent, slot, child, drop, arena_, out);
    }
    case EdgeKind::Complete: {
      if (!restrict) {
        out = *a;
        return true;
      }
      Graph g = arena_.view(*a);
      out = unifier_.copy(g, ctx_.grammar.drop_all(chart_.items[e.head].cxn), arena_);
      return true;
    }
  }
  return false;
}

GraphRef Deriver::replay(std::uint32_t item, const Derivation& d) {
  // Analyses share most of their parts: each part's full structure is built once (the
  // inputs of a unification stay intact in the arena, so it can be reused).
  Slot& slot = slots_[item];
  const auto rank = static_cast<std::size_t>(&d - slot.list.data());
  if (rank < slot.full.size() && slot.full[rank].node_count != 0) return slot.full[rank];
  const Edge& e = chart_.edges[d.edge];
  // A word's structure has no restriction to undo: the one drawn is the full one.
  if (e.kind == EdgeKind::Lexical) return d.fs;
  GraphRef a, b, out;
  a = replay(e.tail1, slots_[e.tail1].list[d.rank1]);
  if (e.kind == EdgeKind::Extend) b = replay(e.tail2, slots_[e.tail2].list[d.rank2]);
  if (!combine(e, &a, &b, false, out)) out = d.fs;
  if (slot.full.size() <= rank) slot.full.resize(rank + 1);
  slot.full[rank] = out;
  return out;
}

const Deriver::Derivation* Deriver::get(std::uint32_t item, std::uint32_t k) {
  if (!slots_[item].started) start(item);
  while (slots_[item].list.size() <= k) {
    Slot& slot = slots_[item];
    if (slot.heap.empty()) return nullptr;
    if (unifications() >= ctx_.options.max_unifications) {
      stopped_by_ = "max-unifications";
      return nullptr;
    }
    if (ctx_.timed_out()) {
      stopped_by_ = "timeout";
      return nullptr;
    }
    std::pop_heap(slot.heap.begin(), slot.heap.end());
    Candidate c = slot.heap.back();
    slot.heap.pop_back();
    const Edge e = chart_.edges[c.edge];
    // The tails' derivations at the candidate's ranks (copied: lists grow while we work).
    std::optional<Derivation> d1, d2;
    if (e.kind != EdgeKind::Lexical) {
      const Derivation* p = get(e.tail1, c.rank1);
      if (!p) continue;
      d1 = *p;
    }
    if (e.kind == EdgeKind::Extend) {
      const Derivation* p = get(e.tail2, c.rank2);
      if (!p) continue;
      d2 = *p;
    }
    Slot& here = slots_[item];
    double actual = e.weight + (d1 ? d1->score : 0.0) + (d2 ? d2->score : 0.0);
    if (actual < c.score - 1e-9) {  // the estimate was optimistic: queue it at its real score
      c.score = actual;
      here.heap.push_back(c);
      std::push_heap(here.heap.begin(), here.heap.end());
      continue;
    }
    GraphRef fs;
    bool ok = build(e, d1 ? &*d1 : nullptr, d2 ? &*d2 : nullptr, fs);
    // The next candidates of this edge. Every pair of ranks has one predecessor, (r1, r2 - 1)
    // or, in the first column, (r1 - 1, 0), so no candidate is queued twice.
    if (e.kind == EdgeKind::Extend) push(here, e, c.edge, c.rank1, c.rank2 + 1);
    if (e.kind != EdgeKind::Lexical && c.rank2 == 0) push(here, e, c.edge, c.rank1 + 1, 0);
    if (ok) here.list.push_back(Derivation{actual, fs, c.edge, c.rank1, c.rank2});
  }
  return &slots_[item].list[k];
}

void Deriver::collect(std::uint32_t item, const Derivation& d, std::vector<ConstructNode>& tree,
                      std::uint32_t node) const {
  const Table& t = ctx_.table;
  const Edge& e = chart_.edges[d.edge];
  if (e.kind == EdgeKind::Lexical) {
    tree[node].candidate = static_cast<int>(e.tail1);
    return;
  }
  // A finished instance: walk its chain of active derivations back to the first constituent.
  // Its children go on top of the shared stack (deeper calls push above them and pop back).
  const std::size_t first = children_.size();
  const Derivation* a = &slots_[e.tail1].list[d.rank1];
  std::uint32_t a_item = e.tail1;
  while (true) {
    const Edge& ae = chart_.edges[a->edge];
    if (ae.kind == EdgeKind::Project) {
      children_.push_back(TreeChild{ae.constituent, ae.tail1, a->rank1});
      break;
    }
    children_.push_back(TreeChild{ae.constituent, ae.tail2, a->rank2});
    a_item = ae.tail1;
    a = &slots_[a_item].list[a->rank1];
  }
  std::reverse(children_.begin() + static_cast<std::ptrdiff_t>(first), children_.end());
  const std::size_t last = children_.size();
  const Item& finished = chart_.items[e.tail1];
  auto ks = t.constituents(t.construction(finished.cxn));
  for (std::size_t r = 0; r < ks.size(); ++r) {
    if (!((finished.filled >> r) & 1u)) tree[node].omitted.emplace_back(t.str(ks[r].name));
  }
  tree[node].children.reserve(last - first);
  for (std::size_t x = first; x < last; ++x) {
    const TreeChild child = children_[x];  // a copy: deeper calls may move the stack
    const Item& ci = chart_.items[child.item];
    ConstructNode n;
    n.construction = ci.cxn;
    n.begin = ci.begin;
    n.end = ci.end;
    n.role = std::string(t.str(t.all_constituents()[child.constituent].name));
    tree.push_back(std::move(n));
    auto index = static_cast<std::uint32_t>(tree.size() - 1);
    tree[node].children.push_back(index);
    collect(child.item, slots_[child.item].list[child.rank], tree, index);
  }
  children_.resize(first);
  (void)item;
}

std::uint32_t Deriver::tree(std::uint32_t item, const Derivation& d,
                            std::vector<ConstructNode>& tree) const {
  const Item& it = chart_.items[item];
  ConstructNode root;
  root.construction = it.cxn;
  root.begin = it.begin;
  root.end = it.end;
  tree.push_back(std::move(root));
  auto index = static_cast<std::uint32_t>(tree.size() - 1);
  collect(item, d, tree, index);
  return index;
}

}  // namespace construe::analysis
