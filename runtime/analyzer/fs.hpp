// Run-time feature structures: small rooted graphs of typed slots, stored in an arena, and
// the unification that combines a constituent's structure with its parent's. The canonical
// structures come from the table; every structure built at run time is a new slice of the
// arena (inputs stay intact, so one structure can take part in many combinations).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "construe/table/table.hpp"

namespace construe::analysis {

inline constexpr std::uint32_t kNone = format::kNone;

// Same layout as the table's records, so that canonical structures are read in place.
using Node = format::NodeRecord;
using Arc = format::ArcRecord;

// A structure: its nodes, whose arcs_begin index into `arcs`; node 0 is the root.
struct Graph {
  const Node* nodes = nullptr;
  std::uint32_t node_count = 0;
  const Arc* arcs = nullptr;
  bool empty() const { return node_count == 0; }
};

// The slice of the arena holding one structure built at run time.
struct GraphRef {
  std::uint32_t nodes_begin = 0, node_count = 0, arcs_begin = 0;
};

// Strings made at run time (a number's digits) get ids after the table's strings.
class AtomPool {
 public:
  explicit AtomPool(const Table& t) : table_(&t) {}
  StringId intern(std::string_view s);
  std::string_view str(StringId id) const;
  void clear() { dynamic_.clear(); }

 private:
  const Table* table_;
  std::vector<std::string> dynamic_;
};

class Arena {
 public:
  Graph view(GraphRef r) const {
    return Graph{nodes_.data() + r.nodes_begin, r.node_count, arcs_.data() + r.arcs_begin};
  }
  void clear() {
    nodes_.clear();
    arcs_.clear();
  }
  std::size_t bytes() const {
    return nodes_.capacity() * sizeof(Node) + arcs_.capacity() * sizeof(Arc);
  }
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
};

// The canonical structure stored in the table at [begin, begin + count).
Graph table_graph(const Table& t, std::uint32_t begin, std::uint32_t count);

// Arcs of a node in `g`.
inline std::span<const Arc> arcs_of(const Graph& g, std::uint32_t node) {
  const Node& n = g.nodes[node];
  return {g.arcs + n.arcs_begin, n.arcs_count};
}
// The target of `role` from `node`, or kNone.
std::uint32_t follow(const Graph& g, std::uint32_t node, StringId role);

// Unifies `b`'s root with node `slot` of `a` and writes the result, rooted at `a`'s root, to
// the arena. Arcs of the result's root whose role is in `drop_roles` (sorted) are left out,
// with everything reachable only through them: the restriction that keeps finished
// constituents out of further work. `set_atom`/`atom` give a node of `b` a string value
// first (a number's digits). Returns false when the structures clash.
class Unifier {
 public:
  Unifier(const Table& t, const AtomPool& atoms) : table_(t), atoms_(atoms) {}
  bool unify(const Graph& a, std::uint32_t slot, const Graph& b,
             std::span<const StringId> drop_roles, Arena& out, GraphRef& result);
  // Copies `g` into the arena with a root restriction and, optionally, one node's atom set.
  GraphRef copy(const Graph& g, std::span<const StringId> drop_roles, Arena& out,
                std::uint32_t atom_node = kNone, StringId atom = kNone);
  std::uint64_t unifications() const { return unifications_; }
  std::uint64_t failures() const { return failures_; }

 private:
  struct Slot {
    std::uint32_t parent;
    std::uint32_t type;
    std::uint32_t atom;
    std::uint16_t flags;
    std::uint32_t extra_arcs;  // head of the list of arcs merged in (index into extra_), or kNone
  };
  struct ExtraArc {
    StringId role;
    std::uint32_t target;
    std::uint32_t next;
  };
  void load(const Graph& g, std::uint32_t base);
  std::uint32_t find(std::uint32_t x);
  std::uint32_t arc_of(std::uint32_t rep, StringId role);
  bool merge_types(Slot& into, const Slot& other) const;
  void emit(std::uint32_t root, std::span<const StringId> drop_roles, Arena& out, GraphRef& result);

  struct Origin {
    const Graph* graph;
    std::uint32_t node;
    std::uint32_t base;  // slot index of the graph's node 0
  };
  bool atoms_equal(StringId a, StringId b) const;
  bool has_arcs(std::uint32_t rep) const;

  const Table& table_;
  const AtomPool& atoms_;
  std::vector<Slot> slots_;
  std::vector<Origin> origin_;
  std::vector<ExtraArc> extra_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> work_;
  std::vector<std::uint32_t> order_, index_;
  std::vector<Arc> scratch_arcs_;
  // The result is built here and appended to the arena only at the end: the inputs may be
  // slices of that same arena, which appending can move.
  std::vector<Node> out_nodes_;
  std::vector<Arc> out_arcs_;
  std::uint64_t unifications_ = 0, failures_ = 0;
};

}  // namespace construe::analysis
