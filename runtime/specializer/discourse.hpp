// Discourse state across the utterances of a dialog: a LIFO stack of the object descriptors
// mentioned so far, used to resolve pronouns and the anaphoric "one", and a pending request
// the solver asked back about ("which red box?"), which the next fragment completes.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "table/table.hpp"

namespace construe {

// The narrow view of the world the discourse needs for "one": which objects fit a
// descriptor. The solver implements it; the specializer never sees the solver's internals.
class ReferenceQuery {
 public:
  virtual ~ReferenceQuery() = default;
  virtual std::vector<std::string> matching(const nlohmann::json& descriptor) const = 0;
};

class Discourse {
 public:
  // `table` gives the ontology for the semantic check of pronoun antecedents.
  explicit Discourse(const Table& table) : table_(&table) {}

  // Resolves the n-tuple's pronouns, anaphoric "one"s and (when a clarification is pending)
  // fragment answers; records its descriptors as referents; strips internal fields.
  nlohmann::json resolve(nlohmann::json ntuple, const ReferenceQuery* world = nullptr);

  // The solver asked back about the descriptor at `pointer` (a JSON pointer) of `pending`.
  void await_clarification(nlohmann::json pending, std::string pointer);
  bool awaiting() const { return pending_.has_value(); }
  void clear();
  // Most recent last.
  const std::vector<nlohmann::json>& referents() const { return stack_; }

 private:
  bool compatible(const nlohmann::json& antecedent, const nlohmann::json& pronoun) const;
  std::optional<nlohmann::json> antecedent_for(const nlohmann::json& pronoun) const;
  nlohmann::json resolve_one(const nlohmann::json& one, const ReferenceQuery* world) const;
  void walk(nlohmann::json& j, const ReferenceQuery* world);

  const Table* table_;
  std::vector<nlohmann::json> stack_;
  std::optional<nlohmann::json> pending_;
  std::string pointer_;
};

// An object descriptor: an object with a "type", "referent", "pronoun" or "anaphoric_one".
bool is_descriptor(const nlohmann::json& j);

}  // namespace construe
