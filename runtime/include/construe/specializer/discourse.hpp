// Discourse state across the utterances of a dialog: a LIFO stack of the object descriptors
// mentioned so far, used to resolve pronouns and the anaphoric "one". It works on the typed
// request (construe/request/request.hpp): the specializer's n-tuple is read into one first
// (request::read_specialized keeps the internal gender and accepted type a pronoun agrees
// by). A clarification answer ("the small one" after "which red cup?") is a fragment: it
// passes through unresolved, because the application, which knows the candidates it asked about,
// merges it into the pending request (docs/solver.md, "Clarification"); remember() then
// records the completed request's descriptors.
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

// The narrow view of the task's state the discourse needs for "one": the names of the
// objects a descriptor fits. The application provides one (app::Application::reference_query);
// the specializer never sees the task's internals.
using ReferenceQuery =
    std::function<std::vector<std::string>(const request::ObjectDescriptor& descriptor)>;

// One entry of the referent stack: a descriptor as it was mentioned (after resolution), the
// object it was found to be, if any, and for a group ("the cup and the jar") the serials of
// its members.
struct Referent {
  request::ObjectDescriptor descriptor;
  std::optional<std::string> object;
  std::vector<std::uint64_t> members;
};

// The specializer's n-tuple after the discourse: its JSON form (without a version, as the
// specializer's n-tuples carry none) and the request, or where it breaks the contract.
struct Resolved {
  nlohmann::json ntuple;
  request::Parsed<request::Request> request;
};

class Discourse {
 public:
  // `table` gives the ontology for the semantic check of pronoun antecedents, `words` the
  // task's general type, what "one" takes over and the units (Specializer::task()); both
  // must outlive the discourse.
  Discourse(const Table& table, const TaskWords& words);

  // Resolves the request's pronouns and anaphoric "one"s, records its descriptors as
  // referents and gives every descriptor still without a category the task's general type.
  // A fragment is only given its type. The fault, when the resolved request breaks the
  // contract (a descriptor left without a category, a group where one object is meant).
  std::optional<request::Error> resolve(request::Request& r, const ReferenceQuery* world = nullptr);
  // The specializer's n-tuple read (request::read_specialized), resolved and written back.
  // One the contract does not allow is not resolved: its JSON is the specializer's without
  // the internal fields.
  Resolved read(const nlohmann::json& specialized, const ReferenceQuery* world = nullptr);
  // read(), the JSON form only.
  nlohmann::json resolve(const nlohmann::json& specialized, const ReferenceQuery* world = nullptr);
  // Records the descriptors of a request that was completed elsewhere (a clarification
  // answered through the solver), without resolving anything.
  void remember(const request::Request& r);
  void remember(const nlohmann::json& ntuple);
  // Records that the descriptor at `pointer` (a JSON pointer into the request last passed
  // to resolve() or remember()) was found to be the object `object`: a later pronoun
  // for it names that object, whatever has happened to it since (a thing moved away from
  // where it was described). A pointer the last request has no descriptor at is ignored.
  void ground(std::string_view pointer, const std::string& object);
  void clear() {
    stack_.clear();
    serials_.clear();
    last_.clear();
  }
  // Most recent last.
  const std::vector<Referent>& referents() const { return stack_; }

 private:
  struct Walk;  // one pass over a request (discourse.cpp)

  bool compatible(const request::ObjectDescriptor& antecedent,
                  const request::ObjectDescriptor& pronoun) const;
  std::optional<Referent> antecedent_for(const request::ObjectDescriptor& pronoun) const;
  request::ObjectDescriptor resolve_one(const request::ObjectDescriptor& one,
                                        const ReferenceQuery* world) const;
  std::optional<std::vector<request::ObjectDescriptor>> group_members(
      const Referent& group, const request::ObjectDescriptor& pronoun) const;
  void push(Referent r, const std::string& path);
  void push_group(const std::vector<request::ObjectDescriptor>& list, const std::string& path);
  Referent* mentioned_at(std::string_view path);
  // The serial of the referent the last request recorded at `path`, and a serial's place
  // on the stack (none once it has left).
  std::optional<std::uint64_t> serial_at(std::string_view path) const;
  std::optional<std::size_t> index_of(std::uint64_t serial) const;
  void take_in_answer(const request::Predication& p, const std::string& path);

  const Table* table_;
  const TaskWords* words_;
  std::vector<request::Qualifier> one_takes_;  // words_->one_takes, the qualifiers named
  std::vector<Referent> stack_;
  std::vector<std::uint64_t> serials_;  // parallel to stack_: the order of mention
  std::uint64_t next_serial_ = 0;
  // The last request's descriptors: JSON pointer and the serial of the referent recorded.
  std::vector<std::pair<std::string, std::uint64_t>> last_;
};

}  // namespace construe
