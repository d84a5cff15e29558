// One dialog with the robot as the server keeps it: a dialog session (analyzer, specializer
// with its discourse state, solver) on a table, in its own world, recording where things went
// during each turn for the scene picture, and the last turns for the page to look at again.
// This is the only file of the server that talks to the dialog session's API and the robot
// application (apps/robot) behind it.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "construe/analyzer/analyzer.hpp"
#include "construe/result.hpp"
#include "construe/table/table.hpp"
#include "construe/world/spec.hpp"

namespace construe::serve {

// What the page shows of one turn besides the `ecg run` record.
struct TurnView {
  nlohmann::json record;    // what `ecg run` prints for the turn
  nlohmann::json analysis;  // what `ecg analyze` prints for the utterance
  std::string scene;        // the room after the turn (SVG), with the robot's way
};

class RobotSession {
 public:
  static Result<std::unique_ptr<RobotSession>, Error> create(std::shared_ptr<const Table> table,
                                                             const world::WorldSpec& world,
                                                             std::uint64_t seed,
                                                             const AnalyzerOptions& analyzer);
  ~RobotSession();
  RobotSession(const RobotSession&) = delete;
  RobotSession& operator=(const RobotSession&) = delete;

  // One utterance; the turn's number (from 1) is in the record as "turn".
  const TurnView& say(std::string_view utterance);
  // The world as before the last turn that changed it; false when there is none.
  bool undo();
  // {"objects": [...], "room": {...}} as the solver reports the world.
  nlohmann::json world_json() const;
  // The room now, with the last turn's tracks.
  std::string scene() const;
  // Turn `n` (from 1) when it is still kept (the last 100 are).
  const TurnView* turn(std::size_t n) const;
  std::size_t turns() const { return first_kept_ + views_.size() - 1; }

  // Goes on with a new table: the world stays as it is; what was said before is forgotten
  // by the discourse (a new grammar may not read it the same way).
  Result<void, Error> adopt(std::shared_ptr<const Table> table);
  const Table& table() const { return *table_; }

 private:
  struct Dialog;
  RobotSession() = default;
  std::shared_ptr<const Table> table_;
  world::WorldSpec spec_;
  std::uint64_t seed_ = 1;
  AnalyzerOptions analyzer_;
  std::unique_ptr<Dialog> dialog_;
  std::deque<TurnView> views_;
  std::size_t first_kept_ = 1;
  std::string title_;
};

}  // namespace construe::serve
