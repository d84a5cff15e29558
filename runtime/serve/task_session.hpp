// One dialog as the server keeps it: a dialog session (analyzer, specializer with its
// discourse state) on a table, over the task's application in its own state, and the last
// turns for the page to look at again. This is the only file of the server that talks to
// the dialog session's API and to the application behind it, only through the application
// interface (construe/app/application.hpp).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "construe/analyzer/analyzer.hpp"
#include "construe/app/application.hpp"
#include "construe/result.hpp"
#include "construe/table/table.hpp"

namespace construe::serve {

// What the page shows of one turn besides the `ecg run` record.
struct TurnView {
  nlohmann::json record;    // what `ecg run` prints for the turn
  nlohmann::json analysis;  // what `ecg analyze` prints for the utterance
  std::string scene;        // the picture of the state after the turn (SVG)
};

class TaskSession {
 public:
  // `applications` makes the session's application, and a fresh one for a new table.
  static Result<std::unique_ptr<TaskSession>, Error> create(std::shared_ptr<const Table> table,
                                                            app::Factory applications,
                                                            const AnalyzerOptions& analyzer);
  ~TaskSession();
  TaskSession(const TaskSession&) = delete;
  TaskSession& operator=(const TaskSession&) = delete;

  // One utterance; the turn's number (from 1) is in the record as "turn".
  const TurnView& say(std::string_view utterance);
  // The state as before the last turn that changed it; false when there is none.
  bool undo();
  // The task's state as the records carry it (the robot: {"objects": [...]}).
  nlohmann::json state_json() const;
  // The picture of the state now, with what happened in the last turn.
  std::string scene() const;
  // Turn `n` (from 1) when it is still kept (the last 100 are).
  const TurnView* turn(std::size_t n) const;
  std::size_t turns() const { return first_kept_ + views_.size() - 1; }

  // Goes on with a new table: the state stays as it is; what was said before is forgotten
  // by the discourse (a new grammar may not read it the same way).
  Result<void, Error> adopt(std::shared_ptr<const Table> table);
  const Table& table() const { return *table_; }

 private:
  struct Dialog;
  TaskSession() = default;
  // A dialog session over a new application; `from` (when given) is the state it starts in.
  static Result<std::unique_ptr<Dialog>, Error> open_dialog(const Table& table,
                                                            const app::Factory& applications,
                                                            const AnalyzerOptions& analyzer,
                                                            const app::Snapshot* from);
  std::shared_ptr<const Table> table_;
  app::Factory applications_;
  AnalyzerOptions analyzer_;
  std::unique_ptr<Dialog> dialog_;
  std::deque<TurnView> views_;
  std::size_t first_kept_ = 1;
  std::string title_;
};

}  // namespace construe::serve
