// What `ecg serve` serves: one or more grammars (each by language, built from its .prefs
// by the ecgc program, or a prebuilt table), the dialog sessions with the task's
// application (construe/app/application.hpp), corpus runs,
// and the watcher that rebuilds a grammar when one of its files is saved. A rebuilt table is
// used by every request that starts after the swap; sessions go on in their own worlds; a
// grammar with errors keeps its last good table in service and says so.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/app/application.hpp"
#include "construe/result.hpp"
#include "construe/serve/http.hpp"
#include "construe/world/spec.hpp"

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

// The task the sessions talk to. `open` makes the applications of a session from the
// state a request brings (JSON; null: the task's starting state) and a seed; its error
// says what is wrong with the state.
struct TaskSpec {
  std::string name;
  std::function<Result<app::Factory, Error>(const nlohmann::json& state, std::uint64_t seed)> open;
};

struct WorkbenchConfig {
  std::vector<GrammarSpec> grammars;
  std::filesystem::path ecgc;      // the compiler program
  std::filesystem::path work_dir;  // where built tables are written
  std::filesystem::path assets;    // the page's files
  TaskSpec task;                   // what the sessions talk to
  world::WorldSpec world;          // the corpus runs' world (the robot's corpora)
  AnalyzerOptions analyzer;        // bounds every analysis (words, time, memory)
  Limits limits;
  int corpus_jobs = 0;       // 0: every core
  bool rerun_corpus = true;  // after a successful rebuild
};

class Workbench {
 public:
  // Builds every grammar once; a grammar that does not build is an error here.
  static Result<std::unique_ptr<Workbench>, Error> open(WorkbenchConfig config);
  ~Workbench();
  Workbench(const Workbench&) = delete;
  Workbench& operator=(const Workbench&) = delete;

  // Every request of the HTTP API and the page (docs/serve.md).
  Response handle(const Request& request);

  // Rebuilds the grammars whose files changed since the last look; what it did, one line
  // per rebuilt grammar. The watcher calls it; tests may too.
  std::vector<std::string> check_files();
  // Looks at the grammars' files every `interval` on a thread of its own until destruction.
  void watch(std::chrono::milliseconds interval);

  struct State;  // state.hpp

 private:
  explicit Workbench(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
  struct Watcher;
  std::unique_ptr<Watcher> watcher_;
};

}  // namespace construe::serve
