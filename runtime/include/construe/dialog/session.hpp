// A dialog with the robot: each utterance goes through the analyzer, the specializer with
// its discourse state, and the solver acting in the world; the session keeps what lasts
// from one turn to the next (referents, a pending clarification, the world, undo states).
// `ecg run` (sentences), `ecg chat` and `ecg eval` all talk through it.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/reply/reply.hpp"
#include "construe/result.hpp"
#include "construe/solver/solver.hpp"
#include "construe/table/table.hpp"
#include "construe/world/world.hpp"

namespace construe::dialog {

// The table's ontology as the solver's subtype oracle (names looked up once), for sessions
// and for the corpus tools' reference queries.
solver::TypeOracle make_oracle(const Table& t);

struct Options {
  std::uint64_t seed = 1;  // the solver's generator for indefinite descriptions
  AnalyzerOptions analyzer;
  std::size_t undo_depth = 32;
};

struct Turn {
  std::string input;
  AnalysisResult analysis;
  nlohmann::json ntuple;  // the specializer's n-tuple, discourse resolved
  solver::Outcome outcome;
  double analysis_us = 0, specialization_us = 0, solving_us = 0;
  // {"input", "reply", "status", "ntuple", "actions", "world", "answer"?, "pending"?,
  //  "analysis": {"ok", "partial", "cost", "unknown_words"}}: the record `ecg run` prints.
  nlohmann::json record() const;
};

class Session {
 public:
  // The world is the session's; the table must outlive the session.
  static Result<Session, Error> create(const Table& table, std::unique_ptr<world::RobotApi> world,
                                       Options options = {});
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  // One utterance: always a turn with a reply, whatever the input (an empty line, unknown
  // words, a sentence with no analysis, a command the world refuses).
  Turn say(std::string_view utterance);
  // Puts the world back as it was before the last turn that changed it; false if none.
  bool undo();

  world::RobotApi& world();
  const Table& table() const;
  // Type names of the table's ontology for the solver: is every `sub` a `super`?
  const solver::TypeOracle& type_oracle() const;
  // The table's reply wording (docs/replies.md), for words beyond the turns' replies.
  const reply::Replies& replies() const;

 private:
  struct State;
  explicit Session(std::unique_ptr<State> s);
  std::unique_ptr<State> state_;
};

}  // namespace construe::dialog
