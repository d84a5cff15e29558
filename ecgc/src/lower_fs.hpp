// Compile-time feature structures: the canonical instance of every construction, built the
// way the ICSI analyzer instantiates one (ecg-language.md section 11.4), and lexical items
// (a token's parent instance plus its inflection's and its own constraints). Private to ecgc.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ecgc/grammar.hpp"

namespace ecgc::lower {

inline constexpr std::uint16_t kFlagNegated = 1;
inline constexpr std::uint16_t kFlagUnidirectional = 2;

// A finished feature structure: node 0 is the root; every node is reachable from it.
struct Fs {
  struct Node {
    std::optional<Type> type;
    std::uint16_t flags = 0;
    std::optional<std::string> atom;                          // a string value, without quotes
    std::vector<std::pair<std::string, std::uint32_t>> arcs;  // role -> node, sorted by role
  };
  std::vector<Node> nodes;
  // Follows `parts` from the root; nullopt when an arc is missing.
  std::optional<std::uint32_t> path(const std::vector<std::string>& parts) const;
};

// A graph under construction, with union-find over its nodes.
class FsBuilder {
 public:
  explicit FsBuilder(const Grammar& g) : g_(g) {}

  std::uint32_t add_node(std::optional<Type> type);
  // Copies `fs` in; returns the index its root got.
  std::uint32_t load(const Fs& fs);
  std::uint32_t find(std::uint32_t n) const;
  // The node along `role` from `node`, created typed `declared` when absent.
  std::uint32_t child(std::uint32_t node, const std::string& role, std::optional<Type> declared);
  // Follows a chain from `node`, creating slots typed by the declared role types; nullopt
  // when a step names nothing in the current node's type.
  std::optional<std::uint32_t> walk(std::uint32_t node, const std::vector<std::string>& parts);
  // Unifies two nodes; false (with `failure()` saying why) when they clash.
  bool unify(std::uint32_t a, std::uint32_t b);
  // Applies `<--`, `#` or `<=` with the constraint's value to `node`.
  bool assign(std::uint32_t node, const ConstraintInfo& k);
  // Applies a constraint relative to `node` (identifications and values; order constraints
  // are not part of feature structures). Chains that do not resolve are skipped: the
  // checker reports them where they are written.
  bool apply(std::uint32_t node, const ConstraintInfo& k);
  // Applies schema `s`'s evoked elements and constraints to `node`, skipping value
  // constraints on the chains in `skip_values`.
  bool apply_schema(std::uint32_t node, std::uint32_t s,
                    const std::vector<std::vector<std::string>>& skip_values = {}, int depth = 0);
  // Step 5 of instantiation: every schema-typed node gets its schema's one-step
  // identifications, until nothing changes.
  bool apply_single_step_identifications();
  Fs compact(std::uint32_t root) const;
  const std::string& failure() const { return failure_; }
  std::optional<Type> type_of(std::uint32_t n) const { return nodes_[find(n)].type; }

 private:
  struct Node {
    std::optional<Type> type;
    std::uint16_t flags = 0;
    std::optional<std::string> atom;
    std::vector<std::pair<std::string, std::uint32_t>> arcs;
    mutable std::uint32_t parent = 0;
  };
  bool merge_types(Node& into, const Node& other);
  std::string describe(const Node& n) const;

  const Grammar& g_;
  std::vector<Node> nodes_;
  std::string failure_;
};

// The canonical instance of construction `c`; nullopt (with `why`) when its constraints do
// not unify. `failed` receives the constraint that could not be applied, if one did.
std::optional<Fs> instantiate(const Grammar& g, std::uint32_t c, std::string& why,
                              const ConstraintInfo** failed);

// Whether `filler`'s canonical instance can fill the node `slot` of `owner`'s.
bool can_fill(const Grammar& g, const Fs& owner, std::uint32_t slot, const Fs& filler);

}  // namespace ecgc::lower
