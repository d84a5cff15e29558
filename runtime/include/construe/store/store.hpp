// The result store of `ecg eval`: one SQLite file holding every run (when, with which table
// and corpora, whether it finished), the items, and each item's results per turn and stage.
// The schema and the canned queries are in docs/eval.md. An item's results are written in
// one transaction, so a run killed midway keeps every item it finished, stays marked
// incomplete, and `ecg eval --resume RUN` runs only what is missing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "construe/result.hpp"
#include "construe/store/sqlite.hpp"

namespace construe::store {

constexpr int kSchemaVersion = 1;

struct RunInfo {
  std::int64_t id = 0;
  std::string started, finished;  // ISO 8601, UTC; finished is "" while incomplete
  bool complete = false;
  std::string table_path, table_checksum, table_source_hash;  // hashes in hex
  std::string git_revision;                                   // "" when unknown
  std::vector<std::string> corpora;                           // as resolved when the run began
  std::string options_json;  // the options that select and run items (JSON object)
  std::int64_t items_selected = 0;
  std::int64_t items_done = 0;  // filled by load_run / list_runs
};

// The stages an item's results are split into (the `stage` column).
inline constexpr const char* kStages[] = {"analysis", "semspec", "ntuple", "solver", "world"};

struct StageRecord {
  std::int64_t turn = 0;  // 0-based
  std::string stage;      // one of kStages
  std::int64_t checks = 0, failed = 0;
  std::string why;  // the failed expectations, one per line
  double time_us = 0;
  std::optional<std::int64_t> ok, partial, analyses;  // analysis stage
  std::optional<double> cost;                         //   best analysis cost
  std::string ntuple, status, reply, world;           // "" is stored as NULL
};

enum class Verdict { pass, fail, skip, xfail, xpass };
std::string_view to_string(Verdict v);
std::optional<Verdict> parse_verdict(std::string_view s);

struct ItemRecord {
  std::string file, name;              // the item's identity across runs
  std::int64_t line = 0, ordinal = 0;  // ordinal: position in the run's selection
  std::string tags, input;             // tags space separated; the utterances joined by " | "
  Verdict verdict = Verdict::fail;
  std::string why;  // first lines of the failures, or the skip / expected-failure reason
  double time_us = 0;
  std::vector<StageRecord> stages;
};

struct Store {
  sql::Db db;
};

// Opens or creates the database and its schema; refuses a newer schema version.
Result<Store, Error> open_store(const std::string& path);
// A new, incomplete run; returns its id.
Result<std::int64_t, Error> begin_run(Store& s, const RunInfo& run);
// One item's record and results, in one transaction (replacing an earlier record of the
// same item in the same run).
Result<void, Error> write_item(Store& s, std::int64_t run, const ItemRecord& item);
// Marks the run complete, with its finishing time.
Result<void, Error> finish_run(Store& s, std::int64_t run);

Result<RunInfo, Error> load_run(Store& s, std::int64_t run);
Result<std::vector<RunInfo>, Error> list_runs(Store& s);
// The run's items in selection order, with their stage results.
Result<std::vector<ItemRecord>, Error> load_items(Store& s, std::int64_t run);
// "12", "last" (the newest run) or "last~N" (N runs before it).
Result<std::int64_t, Error> resolve_run(Store& s, const std::string& spec);

std::string now_iso8601();

}  // namespace construe::store
