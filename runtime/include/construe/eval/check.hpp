// What the system did with one utterance of a corpus item, and the checks of the item's
// expectations (docs/corpus.md) against it, stage by stage.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/table/table.hpp"
#include "construe/world/world.hpp"

namespace construe::eval {

// The stages results are counted and stored by (store::kStages spells them).
enum class Stage { analysis, semspec, ntuple, solver, world };
constexpr int kStageCount = 5;
std::string_view stage_name(Stage s);
// analysis:, cxn:, unknown: -> analysis; fact: -> semspec; ntuple(-file): -> ntuple;
// status:, reply: -> solver; world: -> world.
Stage stage_of(corpus::Expectation::Kind k);
// The key of an expectation line as written in a corpus ("ntuple:", "reply~").
std::string_view key_of(corpus::Expectation::Kind k);

struct Observation {
  AnalysisResult analysis;
  nlohmann::json ntuple;  // the language side's n-tuple: specializer + discourse
  bool solved = false;    // whether the solver and the world ran
  std::string status, reply;
  nlohmann::json record;                         // dialog::Turn::record() when solved
  std::vector<world::ObjectInfo> before, after;  // the world around the turn
  nlohmann::json state;  // the application's state JSON after the turn (when solved)
  double analysis_us = 0, specialization_us = 0, solving_us = 0;
};

// "complete", "partial" or "none".
std::string analysis_kind(const AnalysisResult& r);

// Why the expectation does not hold ("expected ..., got ..."), or nothing when it holds.
// `base_dir` is the corpus file's folder, for ntuple-file paths.
std::optional<std::string> check(const Table& table, const Observation& o,
                                 const corpus::Expectation& e, const std::string& base_dir);

// JSON equality where numbers agree within 1e-6 (relative, and absolute near zero).
bool json_close(const nlohmann::json& a, const nlohmann::json& b);

// A world expectation, parsed: "OBJ at X Y within D", "OBJ near OBJ2 within D", "OBJ unmoved".
struct WorldExpectation {
  enum class Kind { at, near, unmoved, facing } kind = Kind::unmoved;
  std::string object, other;
  double x = 0, y = 0, within = 0;  // facing: x is the yaw in degrees, within in degrees
};
std::optional<WorldExpectation> parse_world(std::string_view text);

}  // namespace construe::eval
