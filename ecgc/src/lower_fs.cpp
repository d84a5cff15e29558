#include "lower_fs.hpp"

#include <algorithm>

namespace ecgc::lower {
namespace {

constexpr int kMaxEvokeDepth = 8;

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

bool is_grammar_type(const std::optional<Type>& t) {
  return t && t->valid() && t->lattice != Lattice::Ontology;
}

}  // namespace

std::optional<std::uint32_t> Fs::path(const std::vector<std::string>& parts) const {
  std::uint32_t n = 0;
  for (const std::string& p : parts) {
    const auto& arcs = nodes[n].arcs;
    auto it = std::lower_bound(arcs.begin(), arcs.end(), p,
                               [](const auto& a, const std::string& r) { return a.first < r; });
    if (it == arcs.end() || it->first != p) return std::nullopt;
    n = it->second;
  }
  return n;
}

std::uint32_t FsBuilder::add_node(std::optional<Type> type) {
  Node n;
  n.type = type;
  n.parent = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(std::move(n));
  return nodes_.back().parent;
}

std::uint32_t FsBuilder::load(const Fs& fs) {
  auto base = static_cast<std::uint32_t>(nodes_.size());
  for (const Fs::Node& n : fs.nodes) {
    std::uint32_t i = add_node(n.type);
    nodes_[i].flags = n.flags;
    nodes_[i].atom = n.atom;
    for (const auto& [role, target] : n.arcs)
      nodes_[i].arcs.emplace_back(role, base + target);
  }
  return base;
}

std::uint32_t FsBuilder::find(std::uint32_t n) const {
  while (nodes_[n].parent != n) {
    nodes_[n].parent = nodes_[nodes_[n].parent].parent;
    n = nodes_[n].parent;
  }
  return n;
}

std::uint32_t FsBuilder::child(std::uint32_t node, const std::string& role,
                               std::optional<Type> declared) {
  std::uint32_t r = find(node);
  for (const auto& [name, target] : nodes_[r].arcs) {
    if (name == role) return find(target);
  }
  std::uint32_t c = add_node(declared);
  nodes_[r].arcs.emplace_back(role, c);
  return c;
}

std::optional<std::uint32_t> FsBuilder::walk(std::uint32_t node,
                                             const std::vector<std::string>& parts) {
  std::uint32_t n = find(node);
  for (const std::string& p : parts) {
    std::optional<Type> t = nodes_[n].type;
    std::optional<Step> step;
    if (is_grammar_type(t)) step = find_step(g_, *t, p);
    if (!step) {
      // An arc made earlier (by unification with a more specific structure) still counts.
      bool found = false;
      for (const auto& [name, target] : nodes_[n].arcs) {
        if (name == p) {
          n = find(target);
          found = true;
          break;
        }
      }
      if (!found) return std::nullopt;
      continue;
    }
    n = child(n, p, step->type);
  }
  return n;
}

std::string FsBuilder::describe(const Node& n) const {
  if (n.atom) return "\"" + *n.atom + "\"";
  if (!n.type) return "an untyped slot";
  std::string s(g_.name(*n.type));
  return n.type->lattice == Lattice::Ontology ? "@" + s : s;
}

bool FsBuilder::merge_types(Node& into, const Node& other) {
  if (!other.type) return true;
  if (!into.type) {
    into.type = other.type;
    into.flags = other.flags;
    return true;
  }
  Type a = *into.type, b = *other.type;
  auto clash = [&](std::string why) {
    failure_ = describe(into) + " and " + describe(other) + " " + why;
    return false;
  };
  if (a.lattice != b.lattice) return clash("belong to different lattices");
  bool a_neg = into.flags & kFlagNegated, b_neg = other.flags & kFlagNegated;
  bool a_uni = into.flags & kFlagUnidirectional, b_uni = other.flags & kFlagUnidirectional;
  if (a_neg || b_neg) {
    if (a_neg && b_neg) return true;  // both exclusions stand; keep the first
    Type excluded = a_neg ? a : b, filler = a_neg ? b : a;
    if (g_.subtype(filler, excluded)) return clash("clash: the slot excludes that type");
    into.type = filler;
    into.flags = 0;
    return true;
  }
  if (a_uni || b_uni) {
    Type bound = a_uni ? a : b, filler = a_uni ? b : a;
    if (a_uni && b_uni) {
      if (!g_.comparable(a, b)) return clash("are incompatible");
      into.type = g_.subtype(b, a) ? b : a;
      return true;
    }
    if (!g_.subtype(filler, bound)) return clash("clash: the filler must be at or below it");
    into.type = filler;
    into.flags = 0;
    return true;
  }
  if (g_.subtype(b, a)) {
    into.type = b;
  } else if (!g_.subtype(a, b)) {
    return clash("are incompatible (neither is below the other)");
  }
  return true;
}

bool FsBuilder::unify(std::uint32_t a, std::uint32_t b) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> work{{a, b}};
  while (!work.empty()) {
    auto [x, y] = work.back();
    work.pop_back();
    std::uint32_t rx = find(x), ry = find(y);
    if (rx == ry) continue;
    Node& nx = nodes_[rx];
    Node& ny = nodes_[ry];
    if (nx.atom && ny.atom && *nx.atom != *ny.atom) {
      failure_ = "the strings \"" + *nx.atom + "\" and \"" + *ny.atom + "\" differ";
      return false;
    }
    if ((nx.atom && !ny.arcs.empty()) || (ny.atom && !nx.arcs.empty())) {
      failure_ = "a string value meets a slot with roles";
      return false;
    }
    if (!merge_types(nx, ny)) return false;
    if (!nx.atom) nx.atom = ny.atom;
    ny.parent = rx;
    for (const auto& [role, target] : ny.arcs) {
      auto it = std::find_if(nx.arcs.begin(), nx.arcs.end(),
                             [&r = role](const auto& arc) { return arc.first == r; });
      if (it == nx.arcs.end()) {
        nx.arcs.emplace_back(role, target);
      } else {
        work.emplace_back(it->second, target);
      }
    }
    ny.arcs.clear();
  }
  return true;
}

bool FsBuilder::assign(std::uint32_t node, const ConstraintInfo& k) {
  Node& n = nodes_[find(node)];
  switch (k.value_kind) {
    case ConstraintInfo::ValueKind::String:
      if (!n.arcs.empty()) {
        failure_ = "the string " + k.value_text + " is assigned to a slot with roles";
        return false;
      }
      n.atom = unquote(k.value_text);
      return true;
    case ConstraintInfo::ValueKind::Ontology:
    case ConstraintInfo::ValueKind::SchemaName: {
      n.type = k.value_type;
      const ast::ConstraintOp op = k.source ? k.source->op : ast::ConstraintOp::Assign;
      n.flags = op == ast::ConstraintOp::Negate           ? kFlagNegated
                : op == ast::ConstraintOp::Unidirectional ? kFlagUnidirectional
                                                          : 0;
      return true;
    }
    default:
      return true;  // an invalid value: reported by the checker
  }
}

bool FsBuilder::apply(std::uint32_t node, const ConstraintInfo& k) {
  if (k.source && k.source->ignored) return true;
  const ast::ConstraintOp op = k.source ? k.source->op : ast::ConstraintOp::Assign;
  if (op == ast::ConstraintOp::Before || op == ast::ConstraintOp::Meets) return true;
  std::optional<std::uint32_t> lhs = walk(node, k.lhs);
  if (!lhs) return true;
  if (op == ast::ConstraintOp::Identify) {
    std::optional<std::uint32_t> rhs = walk(node, k.rhs);
    if (!rhs) return true;
    return unify(*lhs, *rhs);
  }
  return assign(*lhs, k);
}

bool FsBuilder::apply_schema(std::uint32_t node, std::uint32_t s,
                             const std::vector<std::vector<std::string>>& skip_values, int depth) {
  if (depth > kMaxEvokeDepth) return true;
  const SchemaInfo& schema = g_.schemas[s];
  for (const RoleInfo& r : schema.roles) {
    if (r.kind != RoleInfo::Kind::Evoked) continue;
    std::uint32_t slot = child(node, r.name, r.type);
    if (r.type && r.type->lattice == Lattice::Schema &&
        !apply_schema(slot, r.type->index, {}, depth + 1)) {
      return false;
    }
  }
  for (const ConstraintInfo& k : schema.constraints) {
    if (k.overridable() &&
        std::find(skip_values.begin(), skip_values.end(), k.lhs) != skip_values.end()) {
      continue;
    }
    if (!apply(node, k)) return false;
  }
  return true;
}

bool FsBuilder::apply_single_step_identifications() {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> done;  // (node, schema) applied
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
      if (find(i) != i) continue;
      std::optional<Type> t = nodes_[i].type;
      if (!t || t->lattice != Lattice::Schema) continue;
      std::pair<std::uint32_t, std::uint32_t> key{i, t->index};
      if (std::find(done.begin(), done.end(), key) != done.end()) continue;
      done.push_back(key);
      for (const ConstraintInfo& k : g_.schemas[t->index].constraints) {
        if (k.source->ignored || k.source->op != ast::ConstraintOp::Identify) continue;
        if (k.lhs.size() != 1 || k.rhs.size() != 1) continue;
        std::uint32_t a = child(i, k.lhs[0], find_step(g_, *t, k.lhs[0]).value_or(Step{}).type);
        std::uint32_t b = child(i, k.rhs[0], find_step(g_, *t, k.rhs[0]).value_or(Step{}).type);
        if (!unify(a, b)) return false;
      }
      changed = true;
    }
  }
  return true;
}

Fs FsBuilder::compact(std::uint32_t root) const {
  Fs out;
  std::vector<std::uint32_t> index(nodes_.size(), kNoIndex);
  std::vector<std::uint32_t> order{find(root)};
  index[order[0]] = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const auto& [role, target] : nodes_[order[i]].arcs) {
      std::uint32_t t = find(target);
      if (index[t] == kNoIndex) {
        index[t] = static_cast<std::uint32_t>(order.size());
        order.push_back(t);
      }
    }
  }
  out.nodes.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Node& n = nodes_[order[i]];
    Fs::Node& o = out.nodes[i];
    o.type = n.type;
    o.flags = n.flags;
    o.atom = n.atom;
    for (const auto& [role, target] : n.arcs)
      o.arcs.emplace_back(role, index[find(target)]);
    std::sort(o.arcs.begin(), o.arcs.end());
  }
  return out;
}

std::optional<Fs> instantiate(const Grammar& g, std::uint32_t ci, std::string& why,
                              const ConstraintInfo** failed) {
  const ConstructionInfo& c = g.constructions[ci];
  FsBuilder b(g);
  std::uint32_t root = b.add_node(Type{Lattice::Construction, ci});
  std::uint32_t m = b.child(root, "m", c.meaning_type);
  for (const ConstituentInfo& k : c.constituents) {
    std::optional<Type> t;
    if (k.type != kNoIndex) t = Type{Lattice::Construction, k.type};
    b.child(root, k.name, t);
  }
  auto fail = [&](const ConstraintInfo* k) -> std::optional<Fs> {
    why = b.failure();
    if (failed) *failed = k;
    return std::nullopt;
  };
  for (const RoleInfo& e : c.evokes) {
    std::uint32_t slot = b.child(root, e.name, e.type);
    if (e.type && e.type->lattice == Lattice::Schema && !b.apply_schema(slot, e.type->index)) {
      return fail(nullptr);
    }
  }
  std::vector<std::vector<std::string>> assigned_under_m;
  for (BlockKind block : {BlockKind::Meaning, BlockKind::Constructional}) {
    for (const ConstraintInfo& k : c.constraints) {
      if (k.block != block) continue;
      if (!b.apply(root, k)) return fail(&k);
      if (block == BlockKind::Meaning && k.overridable() && !k.lhs.empty() && k.lhs[0] == "m") {
        assigned_under_m.emplace_back(k.lhs.begin() + 1, k.lhs.end());
      }
    }
  }
  std::optional<Type> mt = b.type_of(m);
  if (!mt || mt->lattice != Lattice::Schema) mt = c.meaning_type;
  if (mt && mt->lattice == Lattice::Schema) {
    for (const RoleInfo& r : g.schemas[mt->index].roles) {
      if (r.kind == RoleInfo::Kind::Role) b.child(m, r.name, r.type);
    }
    if (!b.apply_schema(m, mt->index, assigned_under_m)) return fail(nullptr);
  }
  if (!b.apply_single_step_identifications()) return fail(nullptr);
  return b.compact(root);
}

bool can_fill(const Grammar& g, const Fs& owner, std::uint32_t slot, const Fs& filler) {
  FsBuilder b(g);
  std::uint32_t base = b.load(owner);
  std::uint32_t f = b.load(filler);
  return b.unify(base + slot, f);
}

}  // namespace ecgc::lower
