#include "fs.hpp"

#include <algorithm>

namespace construe::analysis {

StringId AtomPool::intern(std::string_view s) {
  for (std::size_t i = 0; i < dynamic_.size(); ++i) {
    if (dynamic_[i] == s) return static_cast<StringId>(table_->string_count() + i);
  }
  dynamic_.emplace_back(s);
  return static_cast<StringId>(table_->string_count() + dynamic_.size() - 1);
}

std::string_view AtomPool::str(StringId id) const {
  if (id < table_->string_count()) return table_->str(id);
  std::size_t i = id - table_->string_count();
  return i < dynamic_.size() ? std::string_view(dynamic_[i]) : std::string_view();
}

Graph table_graph(const Table& t, std::uint32_t begin, std::uint32_t count) {
  auto nodes = t.nodes(begin, count);
  if (nodes.empty()) return Graph{};
  // Table arcs are indexed from the start of the Arcs section.
  return Graph{nodes.data(), count, t.arcs(nodes[0]).data() - nodes[0].arcs_begin};
}

std::uint32_t follow(const Graph& g, std::uint32_t node, StringId role) {
  auto arcs = arcs_of(g, node);
  auto it = std::lower_bound(arcs.begin(), arcs.end(), role,
                             [](const Arc& a, StringId r) { return a.role < r; });
  return it != arcs.end() && it->role == role ? it->target : kNone;
}

void Unifier::load(const Graph& g, std::uint32_t base) {
  for (std::uint32_t i = 0; i < g.node_count; ++i) {
    const Node& n = g.nodes[i];
    slots_[base + i] = Slot{base + i, n.type, n.atom, n.flags, kNone};
    origin_[base + i] = Origin{&g, i, base};
  }
}

std::uint32_t Unifier::find(std::uint32_t x) {
  while (slots_[x].parent != x) {
    slots_[x].parent = slots_[slots_[x].parent].parent;
    x = slots_[x].parent;
  }
  return x;
}

bool Unifier::has_arcs(std::uint32_t rep) const {
  const Origin& o = origin_[rep];
  return o.graph->nodes[o.node].arcs_count > 0 || slots_[rep].extra_arcs != kNone;
}

std::uint32_t Unifier::arc_of(std::uint32_t rep, StringId role) {
  const Origin& o = origin_[rep];
  std::uint32_t t = follow(*o.graph, o.node, role);
  if (t != kNone) return o.base + t;
  for (std::uint32_t e = slots_[rep].extra_arcs; e != kNone; e = extra_[e].next) {
    if (extra_[e].role == role) return extra_[e].target;
  }
  return kNone;
}

bool Unifier::atoms_equal(StringId a, StringId b) const {
  if (a == b) return true;
  const auto strings = static_cast<StringId>(table_.string_count());
  if (a < strings && b < strings) return false;  // table strings are interned: ids compare
  return atoms_.str(a) == atoms_.str(b);
}

bool Unifier::merge_types(Slot& into, const Slot& other) const {
  if (other.type == kNone) return true;
  if (into.type == kNone) {
    into.type = other.type;
    into.flags = other.flags;
    return true;
  }
  const std::uint32_t a = into.type, b = other.type;
  if (table_.types()[a].lattice != table_.types()[b].lattice) return false;
  const bool a_neg = into.flags & format::kNegated, b_neg = other.flags & format::kNegated;
  const bool a_uni = into.flags & format::kUnidirectional,
             b_uni = other.flags & format::kUnidirectional;
  if (a_neg || b_neg) {
    if (a_neg && b_neg) return true;
    std::uint32_t excluded = a_neg ? a : b, filler = a_neg ? b : a;
    if (table_.subtype(filler, excluded)) return false;
    into.type = filler;
    into.flags = 0;
    return true;
  }
  if (a_uni || b_uni) {
    if (a_uni && b_uni) {
      if (!table_.comparable(a, b)) return false;
      into.type = table_.subtype(b, a) ? b : a;
      return true;
    }
    std::uint32_t bound = a_uni ? a : b, filler = a_uni ? b : a;
    if (!table_.subtype(filler, bound)) return false;
    into.type = filler;
    into.flags = 0;
    return true;
  }
  if (table_.subtype(b, a)) {
    into.type = b;
    return true;
  }
  return table_.subtype(a, b);
}

bool Unifier::unify(const Graph& a, std::uint32_t slot, const Graph& b,
                    std::span<const StringId> drop_roles, Arena& out, GraphRef& result) {
  ++unifications_;
  const std::uint32_t total = a.node_count + b.node_count;
  if (slots_.size() < total) {
    slots_.resize(total);
    origin_.resize(total);
  }
  extra_.clear();
  load(a, 0);
  load(b, a.node_count);
  work_.clear();
  work_.emplace_back(slot, a.node_count);
  while (!work_.empty()) {
    auto [x0, y0] = work_.back();
    work_.pop_back();
    std::uint32_t x = find(x0), y = find(y0);
    if (x == y) continue;
    Slot& sx = slots_[x];
    const Slot sy = slots_[y];
    bool clash = (sx.atom != kNone && sy.atom != kNone && !atoms_equal(sx.atom, sy.atom)) ||
                 (sx.atom != kNone && has_arcs(y)) || (sy.atom != kNone && has_arcs(x)) ||
                 !merge_types(sx, sy);
    if (clash) {
      ++failures_;
      return false;
    }
    if (sx.atom == kNone) sx.atom = sy.atom;
    slots_[y].parent = x;
    // Move y's arcs to x: shared roles unify, the others are added to x.
    const Origin oy = origin_[y];
    for (const Arc& arc : arcs_of(*oy.graph, oy.node)) {
      std::uint32_t target = oy.base + arc.target;
      std::uint32_t mine = arc_of(x, arc.role);
      if (mine != kNone) {
        work_.emplace_back(mine, target);
      } else {
        extra_.push_back(ExtraArc{arc.role, target, slots_[x].extra_arcs});
        slots_[x].extra_arcs = static_cast<std::uint32_t>(extra_.size() - 1);
      }
    }
    for (std::uint32_t e = sy.extra_arcs; e != kNone; e = extra_[e].next) {
      ExtraArc moved = extra_[e];
      std::uint32_t mine = arc_of(x, moved.role);
      if (mine != kNone) {
        work_.emplace_back(mine, moved.target);
      } else {
        extra_.push_back(ExtraArc{moved.role, moved.target, slots_[x].extra_arcs});
        slots_[x].extra_arcs = static_cast<std::uint32_t>(extra_.size() - 1);
      }
    }
  }
  emit(find(0), drop_roles, out, result);
  return true;
}

GraphRef Unifier::copy(const Graph& g, std::span<const StringId> drop_roles, Arena& out,
                       std::uint32_t atom_node, StringId atom) {
  if (slots_.size() < g.node_count) {
    slots_.resize(g.node_count);
    origin_.resize(g.node_count);
  }
  extra_.clear();
  load(g, 0);
  if (atom_node != kNone && atom_node < g.node_count) slots_[atom_node].atom = atom;
  GraphRef r;
  emit(0, drop_roles, out, r);
  return r;
}

void Unifier::emit(std::uint32_t root, std::span<const StringId> drop_roles, Arena& out,
                   GraphRef& result) {
  if (index_.size() < slots_.size()) index_.resize(slots_.size(), kNone);
  order_.clear();
  order_.push_back(root);
  index_[root] = 0;
  out_nodes_.clear();
  out_arcs_.clear();
  // Numbers the target's representative on first sight (breadth first) and writes the arc.
  auto add_arc = [&](StringId role, std::uint32_t target) {
    std::uint32_t t = find(target);
    if (index_[t] == kNone) {
      index_[t] = static_cast<std::uint32_t>(order_.size());
      order_.push_back(t);
    }
    out_arcs_.push_back(Arc{role, index_[t]});
  };
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const std::uint32_t rep = order_[i];
    const Origin o = origin_[rep];
    const Slot& slot = slots_[rep];
    const auto arcs_begin = static_cast<std::uint32_t>(out_arcs_.size());
    std::span<const Arc> arcs = arcs_of(*o.graph, o.node);
    if (slot.extra_arcs != kNone || i == 0) {
      // Merged-in arcs or the root's restriction: gather, drop, sort by role.
      scratch_arcs_.clear();
      for (const Arc& arc : arcs)
        scratch_arcs_.push_back(Arc{arc.role, o.base + arc.target});
      for (std::uint32_t e = slot.extra_arcs; e != kNone; e = extra_[e].next) {
        scratch_arcs_.push_back(Arc{extra_[e].role, extra_[e].target});
      }
      if (slot.extra_arcs != kNone) {
        std::sort(scratch_arcs_.begin(), scratch_arcs_.end(),
                  [](const Arc& x, const Arc& y) { return x.role < y.role; });
      }
      for (const Arc& arc : scratch_arcs_) {
        if (i == 0 && std::binary_search(drop_roles.begin(), drop_roles.end(), arc.role)) continue;
        add_arc(arc.role, arc.target);
      }
    } else {
      for (const Arc& arc : arcs)
        add_arc(arc.role, o.base + arc.target);  // already sorted
    }
    Node n{};
    n.type = slot.type;
    n.atom = slot.atom;
    n.flags = slot.flags;
    n.arcs_begin = arcs_begin;
    n.arcs_count = static_cast<std::uint16_t>(out_arcs_.size() - arcs_begin);
    out_nodes_.push_back(n);
  }
  for (std::uint32_t rep : order_)
    index_[rep] = kNone;
  result.nodes_begin = static_cast<std::uint32_t>(out.nodes_.size());
  result.arcs_begin = static_cast<std::uint32_t>(out.arcs_.size());
  result.node_count = static_cast<std::uint32_t>(out_nodes_.size());
  out.nodes_.insert(out.nodes_.end(), out_nodes_.begin(), out_nodes_.end());
  out.arcs_.insert(out.arcs_.end(), out_arcs_.begin(), out_arcs_.end());
}

}  // namespace construe::analysis
