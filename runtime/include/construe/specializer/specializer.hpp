// The specializer: SemSpec in, n-tuple out (docs/ntuple.md), driven entirely by the grammar's
// templates (docs/templates.md) compiled into the table. It knows no schema of any domain.
// Discourse (pronouns, the anaphoric "one", clarification answers) is in discourse.hpp.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "construe/request/request.hpp"
#include "construe/result.hpp"
#include "construe/semspec/semspec.hpp"
#include "construe/table/table.hpp"

namespace construe {

// What the templates tell the engine about the task beyond building n-tuples
// (docs/templates.md, "The task's words"): the maps `discourse` and `units`.
struct TaskWords {
  // The category of a descriptor that names none ("it" with no antecedent, "the small
  // one"); empty: such a descriptor keeps no type.
  std::string general_type;
  // The qualifiers an anaphoric "one" may take over from its antecedent, in the order tried
  // (each the JSON name of a request::Qualifier).
  std::vector<std::string> one_takes;
  request::Units units;  // the units of distance the n-tuples name
};

class Specializer {
 public:
  // Reads the table's template records (validated when the table was opened); an error
  // when the table has none or the task's maps (discourse, units) are unusable.
  static Result<Specializer, Error> create(const Table& table);
  ~Specializer();
  Specializer(Specializer&&) noexcept;
  Specializer& operator=(Specializer&&) noexcept;

  // The n-tuple of one analysis. A SemSpec the templates do not cover gives a
  // `not_understood` n-tuple whose `missing` says what was not found. The result still
  // carries the templates' internal `_` fields for the discourse (request::read_specialized
  // reads them); strip_internal() removes them.
  nlohmann::json specialize(const SemSpec& semspec, std::string_view utterance = {}) const;

  // An n-tuple for an utterance with no analysis at all.
  static nlohmann::json not_understood(std::string_view utterance,
                                       std::vector<std::string> missing);

  const TaskWords& task() const;

  struct Program;  // the compiled templates (defined in specializer.cpp)

 private:
  explicit Specializer(std::unique_ptr<Program> p);
  std::unique_ptr<Program> program_;
};

// Removes the fields whose names start with '_' (discourse information), recursively.
void strip_internal(nlohmann::json& j);

}  // namespace construe
