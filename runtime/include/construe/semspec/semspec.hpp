// The SemSpec: the meaning graph of one analysis — schema instances with their types, roles
// and fillers (other instances, ontology types, strings), bound slots shared as one node —
// and the API the specializer walks it with (role paths such as `m.content.eventProcess`).
// It owns its data and refers to the table only for names.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/table/table.hpp"

namespace construe {

class SemSpec {
 public:
  struct Node {
    TypeId type = format::kNone;                            // kNone: untyped
    std::uint16_t flags = 0;                                // format::NodeFlags
    std::optional<std::string> value;                       // a string filler
    std::vector<std::pair<StringId, std::uint32_t>> roles;  // role name -> node, sorted by id
  };

  SemSpec() = default;
  SemSpec(const Table& table, std::vector<Node> nodes) : table_(&table), nodes_(std::move(nodes)) {}

  bool empty() const { return nodes_.empty(); }
  std::size_t size() const { return nodes_.size(); }
  const Node& node(std::uint32_t n) const { return nodes_[n]; }
  static constexpr std::uint32_t root() { return 0; }
  const Table& table() const { return *table_; }

  // The type's name, "" when untyped.
  std::string_view type_name(std::uint32_t n) const;
  // "schema", "construction", "ontology", ... or "" when untyped.
  std::string_view lattice(std::uint32_t n) const;
  // Whether node n's type is `name` or below it (any lattice).
  bool is_a(std::uint32_t n, std::string_view type_name) const;
  std::optional<std::uint32_t> follow(std::uint32_t n, std::string_view role) const;
  // A dotted role path from the root: "m.content.eventProcess.actionary"; a leading "root."
  // is allowed.
  std::optional<std::uint32_t> at(std::string_view path) const;
  std::optional<std::uint32_t> at(std::uint32_t from, std::string_view path) const;
  std::string_view role_name(StringId id) const { return table_->str(id); }

  // Every node a path reaches from `from` (docs/corpus.md): dotted role names, where a step
  // `^role` goes backwards to any node whose `role` points at the current one. "" is `from`.
  std::vector<std::uint32_t> select(std::uint32_t from, std::string_view path) const;
  // Whether a fact holds at `from`: `PATH is TYPE`, `PATH = VALUE`, `PATH == PATH2`,
  // `PATH exists`, `PATH absent` (paths relative to `from`; "self" or "" is `from` itself).
  // Returns nothing when it holds, else why not.
  std::optional<std::string> check(std::uint32_t from, std::string_view fact) const;
  // Whether node n's type is `type` or below it; `@name` for ontology types.
  bool has_type(std::uint32_t n, std::string_view type) const;
  // A short description of a node for messages: "#12 @box", "#3 = \"Imperative\"".
  std::string describe(std::uint32_t n) const;

  // {"root": 0, "nodes": [{"id", "type", "lattice", "value", "roles": {role: id}}]}:
  // docs/semspec.md describes the shape.
  nlohmann::json to_json() const;
  // Graphviz: one box per node, labelled edges per role, shared nodes drawn once.
  std::string to_dot(std::string_view title = "semspec") const;

 private:
  const std::vector<std::vector<std::pair<StringId, std::uint32_t>>>& referrers() const;

  const Table* table_ = nullptr;
  std::vector<Node> nodes_;
  // Incoming arcs per node, built on the first backward step.
  mutable std::vector<std::vector<std::pair<StringId, std::uint32_t>>> referrers_;
};

}  // namespace construe
