// Corpus runs in the background: a grammar's corpus run end to end (the `ecg eval` runner)
// on a thread of its own, with its progress (items done of all), each item's verdict and
// why it failed, and what changed against the run before (the `ecg compare` logic).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "construe/store/store.hpp"
#include "construe/table/table.hpp"
#include "construe/world/spec.hpp"

namespace construe::serve {

class CorpusRuns {
 public:
  CorpusRuns(std::string corpus, world::WorldSpec world, int jobs);
  ~CorpusRuns();
  CorpusRuns(const CorpusRuns&) = delete;
  CorpusRuns& operator=(const CorpusRuns&) = delete;

  bool available() const { return !corpus_.empty(); }
  const std::string& corpus() const { return corpus_; }
  // Starts a run on `table` unless one is running (then false). `reason` says why
  // ("asked", "grammar changed") and `generation` which table it measures.
  bool start(std::shared_ptr<const Table> table, std::uint64_t generation, std::string reason);
  // {"state": idle|running|done|failed, "done", "total", "passed", "failed", "generation",
  //  "reason", "error"?, "seconds"?}, and when `items`: "items" and "changes".
  nlohmann::json status(bool items) const;

 private:
  void run(std::shared_ptr<const Table> table);

  std::string corpus_;
  world::WorldSpec world_;
  int jobs_;
  mutable std::mutex mutex_;
  std::thread worker_;
  std::atomic<bool> stopping_{false};
  nlohmann::json state_;
  std::vector<store::ItemRecord> current_, previous_;
};

}  // namespace construe::serve
