// A dialog with a task: each utterance goes through the analyzer, the specializer with its
// discourse state, and the application (construe/app/application.hpp) that carries out the
// request; the session keeps what lasts from one turn to the next (referents, the
// application and its undo states). `ecg run` (sentences), `ecg chat`, `ecg eval` and
// `ecg serve` all talk through it.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/app/application.hpp"
#include "construe/reply/reply.hpp"
#include "construe/result.hpp"
#include "construe/table/table.hpp"

namespace construe::dialog {

// The table's ontology as the applications' subtype oracle (names looked up once), for
// sessions and for the corpus tools' reference queries.
app::TypeOracle make_oracle(const Table& t);

struct Options {
  AnalyzerOptions analyzer;
  std::size_t undo_depth = 32;
};

struct Turn {
  std::string input;
  AnalysisResult analysis;
  nlohmann::json ntuple;  // the specializer's n-tuple, discourse resolved
  app::Outcome outcome;
  double analysis_us = 0, specialization_us = 0, solving_us = 0;
  // {"input", "reply", "status", "said", "ntuple", "answer"?, "pending"?, the application's
  //  details (app::Outcome::details), "analysis": {"ok", "partial", "cost",
  //  "unknown_words"}}: the record `ecg run` prints.
  nlohmann::json record() const;
};

class Session {
 public:
  // The application is the session's; the table must outlive the session.
  static Result<Session, Error> create(const Table& table,
                                       std::unique_ptr<app::Application> application,
                                       Options options = {});
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;

  // One utterance: always a turn with a reply, whatever the input (an empty line, unknown
  // words, a sentence with no analysis, a request the application refuses).
  Turn say(std::string_view utterance);
  // Puts the application's state back as it was before the last turn that changed it
  // (status done); false if none.
  bool undo();

  app::Application& application();
  const app::Application& application() const;
  const Table& table() const;
  // Type names of the table's ontology for the application: is every `sub` a `super`?
  const app::TypeOracle& type_oracle() const;
  // The table's reply wording (docs/replies.md), for words beyond the turns' replies.
  const reply::Replies& replies() const;

 private:
  struct State;
  explicit Session(std::unique_ptr<State> s);
  std::unique_ptr<State> state_;
};

}  // namespace construe::dialog
