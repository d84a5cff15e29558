#include "construe/serve/workbench.hpp"

#include <atomic>
#include <condition_variable>
#include <random>
#include <thread>

#include "api_support.hpp"
#include "state.hpp"

namespace construe::serve {

namespace fs = std::filesystem;

struct Workbench::Watcher {
  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  std::thread thread;
};

namespace {

// What building a grammar from its files gave, before it is put in service.
struct Built {
  std::vector<fs::path> files;
  std::uint64_t fingerprint = 0;
  BuildOutcome build;
  std::shared_ptr<const Table> table;  // when the build and the load worked
  std::map<std::string, SourceLocation> definitions;
};

Built build_from_files(const WorkbenchConfig& config, const GrammarSpec& spec,
                       std::uint64_t serial) {
  Built b;
  b.files = grammar_files(spec.prefs);
  b.fingerprint = fingerprint(b.files);
  const fs::path out = config.work_dir / (spec.lang + "-" + std::to_string(serial) + ".ecgt");
  b.build = build_grammar(config.ecgc, spec.prefs, out);
  if (b.build.ok) {
    auto table = Table::open(out.string());
    std::error_code ec;
    fs::remove(out, ec);  // the mapping stays valid after the name is gone
    if (table) {
      b.table = std::make_shared<const Table>(std::move(table).value());
    } else {
      b.build.ok = false;
      b.build.message = "the table ecgc wrote does not load: " + table.error().message;
    }
  }
  b.definitions = definitions(b.files);
  return b;
}

}  // namespace

State::State(WorkbenchConfig c) : config_(std::move(c)) {
  std::random_device seed;
  id_state_ = (static_cast<std::uint64_t>(seed()) << 32) ^ seed();
}

State::~State() {
  // Corpus runs refer to tables held here: they stop first.
  for (auto& [lang, g] : grammars_)
    g.corpus.reset();
}

Workbench::Workbench(std::unique_ptr<State> state) : state_(std::move(state)) {}

Workbench::~Workbench() {
  if (!watcher_) return;
  {
    std::lock_guard lock(watcher_->mutex);
    watcher_->stop = true;
  }
  watcher_->wake.notify_all();
  watcher_->thread.join();
}

Response Workbench::handle(const Request& request) {
  return api::handle(*state_, request);
}

std::vector<std::string> Workbench::check_files() {
  return state_->check_files();
}

Result<std::unique_ptr<Workbench>, Error> Workbench::open(WorkbenchConfig config) {
  if (config.grammars.empty()) return Error{"no grammar to serve"};
  auto w = std::make_unique<State>(std::move(config));
  for (const GrammarSpec& spec : w->config_.grammars) {
    if (w->grammars_.count(spec.lang)) return Error{"two grammars for '" + spec.lang + "'"};
    Grammar g;
    g.spec = spec;
    if (!spec.table.empty()) {
      auto table = Table::open(spec.table.string());
      if (!table) return Error{table.error().message};
      g.table = std::make_shared<const Table>(std::move(table).value());
      g.build.ok = true;
      g.build.table = spec.table.string();
      g.build.message = "a prebuilt table; not watched";
    } else {
      Built b = build_from_files(w->config_, spec, ++w->builds_);
      if (!b.table) return Error{spec.prefs.string() + ": " + b.build.message};
      g.files = std::move(b.files);
      g.fingerprint = b.fingerprint;
      g.build = std::move(b.build);
      g.table = std::move(b.table);
      g.definitions = std::move(b.definitions);
    }
    g.generation = 1;
    g.corpus = std::make_unique<CorpusRuns>(spec.corpus.string(), w->config_.world,
                                            w->config_.corpus_jobs);
    w->grammars_.emplace(spec.lang, std::move(g));
  }
  return std::unique_ptr<Workbench>(new Workbench(std::move(w)));
}

std::optional<Snapshot> State::current(const std::string& lang) const {
  std::lock_guard lock(mutex);
  auto it = grammars_.find(lang);
  if (it == grammars_.end()) return std::nullopt;
  return Snapshot{it->second.table, it->second.generation};
}

std::vector<std::string> State::check_files() {
  std::lock_guard checking(checking_);
  std::vector<std::string> report;
  for (const GrammarSpec& spec : config_.grammars) {
    if (spec.prefs.empty()) continue;
    std::uint64_t before = 0;
    {
      std::lock_guard lock(mutex);
      before = grammars_.at(spec.lang).fingerprint;
    }
    if (fingerprint(grammar_files(spec.prefs)) == before) continue;
    Built b = build_from_files(config_, spec, ++builds_);
    std::lock_guard lock(mutex);
    Grammar& g = grammars_.at(spec.lang);
    g.files = std::move(b.files);
    g.fingerprint = b.fingerprint;
    g.definitions = std::move(b.definitions);
    g.build = std::move(b.build);
    if (b.table) {
      g.table = std::move(b.table);
      ++g.generation;
      if (config_.rerun_corpus && g.corpus->available())
        g.corpus->start(g.table, g.generation, "the grammar changed");
      report.push_back(spec.lang + ": rebuilt (table " + std::to_string(g.generation) +
                       "): " + g.build.message);
    } else {
      report.push_back(spec.lang + ": " + g.build.message +
                       "; the last good table stays in service");
    }
  }
  return report;
}

void Workbench::watch(std::chrono::milliseconds interval) {
  if (watcher_) return;
  watcher_ = std::make_unique<Watcher>();
  watcher_->thread = std::thread([this, interval] {
    std::unique_lock lock(watcher_->mutex);
    while (!watcher_->wake.wait_for(lock, interval, [this] { return watcher_->stop; })) {
      lock.unlock();
      for (const std::string& line : state_->check_files())
        std::fprintf(stderr, "ecg serve: %s\n", line.c_str());
      lock.lock();
    }
  });
}

std::string State::new_session_id() {
  // splitmix64 over a random start: ids nobody guesses by counting.
  id_state_ += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = id_state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(z));
  return buf;
}

}  // namespace construe::serve
