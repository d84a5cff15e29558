// What a workbench holds while it serves (construe/serve/workbench.hpp): the grammars as
// they are served now, the sessions, and the look at the grammars' files. The API's
// handlers (api*.cpp) work on it under its lock.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <optional>
#include "builder.hpp"
#include "construe/serve/workbench.hpp"
#include "construe/table/table.hpp"
#include "corpus_runs.hpp"
#include "grammar_files.hpp"
#include "task_session.hpp"

namespace construe::serve {

// One grammar as it is served now.
struct Grammar {
  GrammarSpec spec;
  std::shared_ptr<const Table> table;
  std::uint64_t generation = 0;  // 1 for the first table, +1 per swap
  BuildOutcome build;            // the last build (failed: `table` is the last good one)
  std::vector<std::filesystem::path> files;
  std::uint64_t fingerprint = 0;
  std::map<std::string, SourceLocation> definitions;
  std::unique_ptr<CorpusRuns> corpus;
};

struct SessionSlot {
  std::mutex mutex;  // one request at a time per session
  std::string lang;
  std::unique_ptr<TaskSession> session;
  std::uint64_t generation = 0;  // of the table the session runs on
};

// A grammar's table and its generation, taken under the lock for one request.
struct Snapshot {
  std::shared_ptr<const Table> table;
  std::uint64_t generation = 0;
};

struct Workbench::State {
  explicit State(WorkbenchConfig c);
  ~State();

  std::optional<Snapshot> current(const std::string& lang) const;
  const WorkbenchConfig& config() const { return config_; }
  std::string new_session_id();
  std::vector<std::string> check_files();

  // The lock guards `grammars_` and `sessions_`.
  mutable std::mutex mutex;
  std::map<std::string, Grammar> grammars_;
  std::map<std::string, std::shared_ptr<SessionSlot>> sessions_;

  WorkbenchConfig config_;
  std::mutex checking_;  // one look at the files at a time
  std::atomic<std::uint64_t> builds_{0};
  std::uint64_t id_state_ = 0;
};

using State = Workbench::State;

}  // namespace construe::serve
