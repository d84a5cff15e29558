#include "corpus_runs.hpp"

#include <chrono>

#include "construe/corpus/corpus.hpp"
#include "construe/eval/compare.hpp"
#include "construe/eval/runner.hpp"

namespace construe::serve {

using nlohmann::json;

namespace {

json item_json(const store::ItemRecord& r) {
  return {{"file", r.file},
          {"name", r.name},
          {"line", r.line},
          {"input", r.input},
          {"verdict", std::string(store::to_string(r.verdict))},
          {"why", r.why},
          {"time_us", r.time_us}};
}

json changes_json(const std::vector<eval::Change>& changes) {
  json out = json::array();
  for (const eval::Change& c : changes)
    out.push_back({{"file", c.file}, {"name", c.name}, {"line", c.line}, {"detail", c.detail}});
  return out;
}

bool held(store::Verdict v) {
  return v == store::Verdict::pass || v == store::Verdict::xfail;
}

}  // namespace

CorpusRuns::CorpusRuns(std::string corpus, world::WorldSpec world, int jobs)
    : corpus_(std::move(corpus)), world_(std::move(world)), jobs_(jobs) {
  state_ = {{"state", "idle"}, {"done", 0}, {"total", 0}};
}

CorpusRuns::~CorpusRuns() {
  stopping_ = true;
  if (worker_.joinable()) worker_.join();
}

bool CorpusRuns::start(std::shared_ptr<const Table> table, std::uint64_t generation,
                       std::string reason) {
  std::lock_guard lock(mutex_);
  if (corpus_.empty() || state_.value("state", "") == "running") return false;
  if (worker_.joinable()) worker_.join();  // finished: its result is in state_
  state_ = {{"state", "running"}, {"done", 0},   {"total", 0},
            {"passed", 0},        {"failed", 0}, {"generation", generation},
            {"reason", reason}};
  worker_ = std::thread([this, table = std::move(table)] { run(table); });
  return true;
}

void CorpusRuns::run(std::shared_ptr<const Table> table) {
  const auto t0 = std::chrono::steady_clock::now();
  auto loaded = corpus::read_corpus(corpus_);
  if (!loaded) {
    std::lock_guard lock(mutex_);
    state_["state"] = "failed";
    state_["error"] = loaded.error().message;
    return;
  }
  std::vector<const corpus::Item*> items;
  std::vector<std::int64_t> ordinals;
  for (const corpus::Item& item : loaded.value().items) {
    ordinals.push_back(static_cast<std::int64_t>(items.size()));
    items.push_back(&item);
  }
  {
    std::lock_guard lock(mutex_);
    state_["total"] = items.size();
  }
  eval::Config config;
  config.table = table.get();
  config.world = world_;
  config.jobs = jobs_;
  std::vector<store::ItemRecord> records;
  std::size_t passed = 0, failed = 0;
  eval::run_items(config, items, ordinals, [&](std::size_t i, eval::ItemRun&& r) {
    if (r.record.verdict != store::Verdict::skip) (held(r.record.verdict) ? passed : failed) += 1;
    records.push_back(std::move(r.record));
    std::lock_guard lock(mutex_);
    state_["done"] = i + 1;
    state_["passed"] = passed;
    state_["failed"] = failed;
    return !stopping_.load();
  });
  std::lock_guard lock(mutex_);
  state_["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stopping_) {
    state_["state"] = "failed";
    state_["error"] = "stopped";
    return;
  }
  state_["state"] = "done";
  if (!current_.empty()) previous_ = std::move(current_);
  current_ = std::move(records);
}

json CorpusRuns::status(bool items) const {
  std::lock_guard lock(mutex_);
  json j = state_;
  j["corpus"] = corpus_;
  if (!items) return j;
  json list = json::array();
  for (const store::ItemRecord& r : current_)
    list.push_back(item_json(r));
  j["items"] = std::move(list);
  if (!previous_.empty()) {
    const eval::Comparison c = eval::compare_runs(previous_, current_, {});
    j["changes"] = {{"broke", changes_json(c.broke)},        {"fixed", changes_json(c.fixed)},
                    {"analyses", changes_json(c.analyses)},  {"cost", changes_json(c.cost)},
                    {"only_before", changes_json(c.only_a)}, {"only_now", changes_json(c.only_b)}};
  }
  return j;
}

}  // namespace construe::serve
