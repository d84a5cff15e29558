// Discourse state across the utterances of a dialog: a LIFO stack of the object descriptors
// mentioned so far, used to resolve pronouns and the anaphoric "one". A clarification
// answer ("the small one" after "which red box?") is a fragment n-tuple: it passes through
// unresolved, because the solver, which knows the candidates it asked about, merges it into
// the pending request (docs/solver.md, "Clarification"); remember() then records the
// completed request's descriptors.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/request/request.hpp"
#include "construe/specializer/specializer.hpp"
#include "construe/table/table.hpp"

namespace construe {

// The narrow view of the world the discourse needs for "one": the names of the objects a
// descriptor fits. The solver provides one (solver::make_reference_query, the same type);
// the specializer never sees the solver's internals.
using ReferenceQuery =
    std::function<std::vector<std::string>(const request::ObjectDescriptor& descriptor)>;

class Discourse {
 public:
  // `table` gives the ontology for the semantic check of pronoun antecedents, `words` the
  // task's general type and what "one" takes over (Specializer::task()); both must outlive
  // the discourse.
  Discourse(const Table& table, const TaskWords& words) : table_(&table), words_(&words) {}

  // Resolves the n-tuple's pronouns and anaphoric "one"s, records its descriptors as
  // referents and strips internal fields. A fragment is only stripped.
  nlohmann::json resolve(nlohmann::json ntuple, const ReferenceQuery* world = nullptr);
  // Records the descriptors of an n-tuple that was completed elsewhere (a clarification
  // answered through the solver), without resolving anything.
  void remember(const nlohmann::json& ntuple);
  // Records that the descriptor at `pointer` (a JSON pointer into the n-tuple last passed
  // to resolve() or remember()) was found to be the world object `object`: a later pronoun
  // for it names that object, whatever has happened to it since (a box pushed away from
  // where it was described). A pointer the last n-tuple has no descriptor at is ignored.
  void ground(std::string_view pointer, const std::string& object);
  void clear() {
    stack_.clear();
    serials_.clear();
    last_.clear();
  }
  // Most recent last.
  const std::vector<nlohmann::json>& referents() const { return stack_; }

 private:
  bool compatible(const nlohmann::json& antecedent, const nlohmann::json& pronoun) const;
  std::optional<nlohmann::json> antecedent_for(const nlohmann::json& pronoun) const;
  nlohmann::json resolve_one(const nlohmann::json& one, const ReferenceQuery* world) const;
  void walk(nlohmann::json& j, const std::string& path, bool hearer, const ReferenceQuery* world,
            bool resolve);
  void push(nlohmann::json descriptor, const std::string& path);
  void push_group(const nlohmann::json& list, const std::string& path);
  std::optional<nlohmann::json> group_members(const nlohmann::json& group,
                                              const nlohmann::json& pronoun) const;
  nlohmann::json* mentioned_at(std::string_view path);
  // The serial of the referent the last n-tuple recorded at `path`, and a serial's place
  // on the stack (none once it has left).
  std::optional<std::uint64_t> serial_at(std::string_view path) const;
  std::optional<std::size_t> index_of(std::uint64_t serial) const;
  void take_in_answer(const nlohmann::json& predication, const std::string& path);

  const Table* table_;
  const TaskWords* words_;
  std::vector<nlohmann::json> stack_;
  std::vector<std::uint64_t> serials_;  // parallel to stack_: the order of mention
  std::uint64_t next_serial_ = 0;
  // The last n-tuple's descriptors: JSON pointer and the serial of the referent recorded.
  std::vector<std::pair<std::string, std::uint64_t>> last_;
};

// An object descriptor: an object with a "type", "referent", "pronoun" or "anaphoric_one".
bool is_descriptor(const nlohmann::json& j);

}  // namespace construe
