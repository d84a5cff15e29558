// The n-tuple path of `ecg run`: n-tuples in order against one world, the clarification
// state carried from one to the next, one JSON record per n-tuple. The sentence path
// (analyzer + specializer) produces n-tuples and calls run_ntuple() the same way.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "construe/solver/solver.hpp"
#include "construe/world/result.hpp"

namespace construe::solver {

// Runs every n-tuple in order and hands each outcome to `emit` as soon as it is ready (to
// be worded and printed as to_json(Outcome): {"reply", "status", "ntuple", ...}).
// `units`: the task's units of distance (construe::TaskWords).
void run_ntuples(const std::vector<nlohmann::json>& ntuples, const request::Units& units,
                 world::RobotApi& world, Session& session, const std::function<void(Outcome)>& emit,
                 const TypeOracle& isa = default_isa);

struct NtupleTextError {
  int line = 0;
  std::string message;
};

// The n-tuples of a file: one JSON object, a JSON array of objects, or JSON lines (one
// object per non-empty line).
world::Result<std::vector<nlohmann::json>, NtupleTextError> parse_ntuple_text(
    std::string_view text);

}  // namespace construe::solver
