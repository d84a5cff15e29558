// What `ecg serve` serves: one or more grammars (each by language, built from its .prefs
// by ecgc, or a prebuilt table), the dialog sessions with the robot, corpus runs, and the
// watcher that rebuilds a grammar when one of its files is saved. A rebuilt table is used
// by every request that starts after the swap; sessions go on in their own worlds; a
// grammar with errors keeps its last good table in service and says so.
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

#include "analyzer/analyzer.hpp"
#include "construe/result.hpp"
#include "serve/builder.hpp"
#include "serve/corpus_runs.hpp"
#include "serve/grammar_files.hpp"
#include "serve/http.hpp"
#include "serve/robot_session.hpp"
#include "table/table.hpp"
#include "world/spec.hpp"

namespace construe::serve {

struct GrammarSpec {
  std::string lang;              // what requests name it by ("en", "es")
  std::filesystem::path prefs;   // built and watched; empty when `table` is given instead
  std::filesystem::path table;   // a prebuilt table, served as it is
  std::filesystem::path corpus;  // a .corpus file or folder; empty: no corpus tab
};

struct Limits {
  std::size_t max_sentence_bytes = 1000;
  std::size_t max_sessions = 256;
  std::size_t max_world_bytes = 32 * 1024;
};

struct WorkbenchConfig {
  std::vector<GrammarSpec> grammars;
  std::filesystem::path ecgc;      // the compiler program
  std::filesystem::path work_dir;  // where built tables are written
  std::filesystem::path assets;    // the page's files
  world::WorldSpec world;          // the sessions' world unless a request brings one
  AnalyzerOptions analyzer;        // bounds every analysis (words, time, memory)
  Limits limits;
  int corpus_jobs = 0;       // 0: every core
  bool rerun_corpus = true;  // after a successful rebuild
};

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
  std::unique_ptr<RobotSession> session;
  std::uint64_t generation = 0;  // of the table the session runs on
};

class Workbench {
 public:
  // Builds every grammar once; a grammar that does not build is an error here.
  static Result<std::unique_ptr<Workbench>, Error> open(WorkbenchConfig config);
  ~Workbench();

  // Every request of the HTTP API and the page (api.cpp).
  Response handle(const Request& request);

  // Rebuilds the grammars whose files changed since the last look; what it did, one line
  // per rebuilt grammar. The watcher thread calls it; tests may too.
  std::vector<std::string> check_files();
  // Polls the grammars' files every `interval` on a thread of its own until destruction.
  void watch(std::chrono::milliseconds interval);

  // Copies of what a request works with, taken under the lock.
  struct Snapshot {
    std::shared_ptr<const Table> table;
    std::uint64_t generation = 0;
  };
  std::optional<Snapshot> current(const std::string& lang) const;
  const WorkbenchConfig& config() const { return config_; }

  // For the API's handlers (api*.cpp): the lock guards `grammars_` and `sessions_`.
  mutable std::mutex mutex;
  std::map<std::string, Grammar> grammars_;
  std::map<std::string, std::shared_ptr<SessionSlot>> sessions_;
  std::string new_session_id();

 private:
  explicit Workbench(WorkbenchConfig config);
  WorkbenchConfig config_;
  std::mutex checking_;  // one look at the files at a time
  std::atomic<std::uint64_t> builds_{0};
  std::uint64_t id_state_;
  struct Watcher;
  std::unique_ptr<Watcher> watcher_;
};

}  // namespace construe::serve
