#include "construe/eval/runner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "construe/dialog/session.hpp"
#include "construe/dialog/understand.hpp"
#include "construe/robot/robot_app.hpp"
#include "construe/solver/solver.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace construe::eval {
namespace {

using Clock = std::chrono::steady_clock;
using Kind = corpus::Expectation::Kind;

double micros_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// The language side only: analysis, specialization and discourse. The discourse may ask
// the world which objects a description fits ("the small one"), so it gets the world as it
// is at the start, which nothing moves: an item's n-tuples are those of a full run as long
// as no earlier turn of it changed the world (items with several turns have solver
// expectations and run in full).
struct LanguageOnly {
  LanguageOnly(const Table& t, Specializer s, std::unique_ptr<app::Application> a)
      : analyzer(t),
        specializer(std::move(s)),
        discourse(t, specializer.task()),
        application(std::move(a)),
        refs(application->reference_query(dialog::make_oracle(t))) {}
  Analyzer analyzer;
  Specializer specializer;
  Discourse discourse;
  std::unique_ptr<app::Application> application;
  ReferenceQuery refs;

  Observation say(const std::string& utterance) {
    dialog::Understood u = dialog::understand(analyzer, specializer, discourse, utterance, &refs);
    Observation o;
    o.analysis = std::move(u.analysis);
    o.ntuple = std::move(u.ntuple);
    o.analysis_us = u.analysis_us;
    o.specialization_us = u.specialization_us;
    return o;
  }
};

// A turn through the session; the world around it from the robot application the session
// holds (none for another task: the world checks are the robot's), and the application's
// state after it (the state checks are every task's).
Observation observe(dialog::Session& session, const app::Application& application,
                    const world::RobotApi* world, const std::string& utterance) {
  Observation o;
  if (world) o.before = world->objects();
  dialog::Turn turn = session.say(utterance);
  if (world) o.after = world->objects();
  o.state = application.state_json();
  o.solved = true;
  o.status = std::string(app::to_string(turn.outcome.status));
  o.reply = turn.outcome.reply;
  o.record = turn.record();
  o.analysis_us = turn.analysis_us;
  o.specialization_us = turn.specialization_us;
  o.solving_us = turn.solving_us;
  o.ntuple = std::move(turn.ntuple);
  o.analysis = std::move(turn.analysis);
  return o;
}

// A fresh application of the task: the factory's, else the robot in the configured world
// (and that world, which the observations read).
Result<std::unique_ptr<app::Application>, Error> make_application(const Config& config,
                                                                  const world::RobotApi** world) {
  if (config.factory) {
    auto made = config.factory();
    if (!made) return Error{"the task's state: " + made.error().message};
    return made;
  }
  auto robot = robot::RobotApplication::create(config.world, config.seed);
  if (!robot) return Error{"the world: " + robot.error().message};
  if (world) *world = &robot.value()->world();
  return std::unique_ptr<app::Application>(std::move(robot).value());
}

// The observations of every turn, or why the item could not run at all.
Result<std::vector<Observation>, Error> run_turns(const Config& config, const corpus::Item& item) {
  std::vector<Observation> out;
  if (config.world_mode == WorldMode::needed && !needs_world(item)) {
    // One analyzer and specializer per worker thread (their set-up costs as much as a few
    // sentences); the discourse starts empty for every item.
    thread_local std::unique_ptr<LanguageOnly> lang;
    if (!lang || &lang->analyzer.table() != config.table) {
      auto spec = Specializer::create(*config.table);
      if (!spec) return spec.error();
      auto application = make_application(config, nullptr);
      if (!application) return application.error();
      lang = std::make_unique<LanguageOnly>(*config.table, std::move(spec).value(),
                                            std::move(application).value());
    }
    lang->discourse.clear();  // each item is a dialog of its own
    for (const corpus::Turn& t : item.turns)
      out.push_back(lang->say(t.utterance));
    return out;
  }
  const world::RobotApi* world = nullptr;
  auto application = make_application(config, &world);
  if (!application) return application.error();
  const app::Application& task = *application.value();  // owned by the session
  auto session = dialog::Session::create(*config.table, std::move(application).value());
  if (!session) return session.error();
  for (const corpus::Turn& t : item.turns)
    out.push_back(observe(session.value(), task, world, t.utterance));
  return out;
}

store::StageRecord stage_record(std::size_t turn, Stage stage, const Observation& o) {
  store::StageRecord r;
  r.turn = static_cast<std::int64_t>(turn);
  r.stage = std::string(stage_name(stage));
  switch (stage) {
    case Stage::analysis:
      r.time_us = o.analysis_us;
      r.ok = o.analysis.ok;
      r.partial = o.analysis.partial;
      r.analyses = static_cast<std::int64_t>(o.analysis.analyses.size());
      if (!o.analysis.analyses.empty()) r.cost = o.analysis.analyses.front().cost;
      break;
    case Stage::semspec:
      break;
    case Stage::ntuple:
      r.time_us = o.specialization_us;
      r.ntuple = o.ntuple.dump();
      break;
    case Stage::solver:
      r.time_us = o.solving_us;
      r.status = o.status;
      r.reply = o.reply;
      break;
    case Stage::world:
      r.world = solver::world_to_json(o.after).dump();
      break;
  }
  return r;
}

std::string describe_failure(const corpus::Item& item, const corpus::Turn& turn,
                             const corpus::Expectation& e, const std::string& why) {
  return item.file + ":" + std::to_string(e.line) + ": '" + turn.utterance + "': expected " +
         std::string(key_of(e.kind)) + " " + e.text + "; " + why;
}

// Checks every expectation; fills the record's stages and failures.
void judge(const Config& config, const corpus::Item& item, ItemRun& run) {
  const std::string base_dir = std::filesystem::path(item.file).parent_path().string();
  std::vector<std::string> failures;
  for (std::size_t t = 0; t < item.turns.size(); ++t) {
    const corpus::Turn& turn = item.turns[t];
    const Observation& o = run.turns[t];
    std::array<store::StageRecord, kStageCount> stages;
    for (int s = 0; s < kStageCount; ++s)
      stages[s] = stage_record(t, static_cast<Stage>(s), o);
    run.failed_lines.emplace_back();
    for (const corpus::Expectation& e : turn.expect) {
      store::StageRecord& r = stages[static_cast<int>(stage_of(e.kind))];
      ++r.checks;
      auto why = check(*config.table, o, e, base_dir);
      if (!why) continue;
      ++r.failed;
      std::string line = describe_failure(item, turn, e, *why);
      // A search cut short may have missed the analysis the corpus expects: say so, since
      // the same item may pass on a less loaded machine or with a longer timeout.
      if (!o.analysis.stopped_by.empty())
        line += " (the analysis was cut short by its " + o.analysis.stopped_by + " limit)";
      r.why += (r.why.empty() ? "" : "\n") + line;
      failures.push_back(std::move(line));
      run.failed_lines.back().push_back(e.line);
    }
    for (int s = 0; s < kStageCount; ++s) {
      const Stage stage = static_cast<Stage>(s);
      // A stage that did not run, or that has nothing of its own to store, is left out.
      if ((stage == Stage::solver || stage == Stage::world) && !o.solved) continue;
      if (stage == Stage::semspec && stages[s].checks == 0) continue;
      run.record.stages.push_back(std::move(stages[s]));
    }
  }
  std::string why;
  for (const std::string& f : failures)
    why += (why.empty() ? "" : "\n") + f;
  if (item.expected_failure) {
    run.record.verdict = failures.empty() ? store::Verdict::xpass : store::Verdict::xfail;
    run.record.why = failures.empty() ? "passes although marked :expected-failure (" +
                                            *item.expected_failure + ")"
                                      : *item.expected_failure + "\n" + why;
  } else {
    run.record.verdict = failures.empty() ? store::Verdict::pass : store::Verdict::fail;
    run.record.why = why;
  }
}

store::ItemRecord base_record(const corpus::Item& item, std::int64_t ordinal) {
  store::ItemRecord r;
  r.file = item.file;
  r.name = item.name;
  r.line = item.line;
  r.ordinal = ordinal;
  for (const std::string& t : item.tags)
    r.tags += (r.tags.empty() ? "" : " ") + t;
  for (const corpus::Turn& t : item.turns)
    r.input += (r.input.empty() ? "" : " | ") + t.utterance;
  return r;
}

}  // namespace

bool needs_world(const corpus::Item& item) {
  for (const corpus::Turn& t : item.turns) {
    for (const corpus::Expectation& e : t.expect) {
      Stage s = stage_of(e.kind);
      if (s == Stage::solver || s == Stage::world) return true;
    }
  }
  return false;
}

ItemRun run_item(const Config& config, const corpus::Item& item, std::int64_t ordinal) {
  ItemRun run;
  run.record = base_record(item, ordinal);
  if (item.skip) {
    run.record.verdict = store::Verdict::skip;
    run.record.why = *item.skip;
    return run;
  }
  auto t0 = Clock::now();
  try {
    auto turns = run_turns(config, item);
    if (!turns) {
      run.record.verdict = store::Verdict::fail;
      run.record.why =
          item.file + ":" + std::to_string(item.line) + ": cannot run: " + turns.error().message;
      return run;
    }
    run.turns = std::move(turns).value();
    judge(config, item, run);
  } catch (const std::exception& e) {
    // A stage that throws is a bug of that stage; the item fails and the run goes on.
    run.record.verdict = item.expected_failure ? store::Verdict::xfail : store::Verdict::fail;
    run.record.why = item.file + ":" + std::to_string(item.line) + ": exception: " + e.what();
  }
  run.record.time_us = micros_since(t0);
  return run;
}

void run_items(const Config& config, const std::vector<const corpus::Item*>& items,
               const std::vector<std::int64_t>& ordinals,
               const std::function<bool(std::size_t, ItemRun&&)>& done) {
  const std::size_t n = items.size();
  unsigned jobs = config.jobs > 0 ? static_cast<unsigned>(config.jobs)
                                  : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(n, 1)));
  std::vector<std::optional<ItemRun>> slots(n);
  std::mutex m;
  std::condition_variable ready;
  std::size_t next = 0;
  bool stop = false;
  auto work = [&] {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard<std::mutex> lock(m);
        if (stop || next == n) return;
        i = next++;
      }
      ItemRun r = run_item(config, *items[i], ordinals[i]);
      std::lock_guard<std::mutex> lock(m);
      slots[i] = std::move(r);
      ready.notify_all();
    }
  };
  std::vector<std::thread> workers;
  for (unsigned j = 0; j < jobs; ++j)
    workers.emplace_back(work);
  for (std::size_t i = 0; i < n; ++i) {
    std::unique_lock<std::mutex> lock(m);
    ready.wait(lock, [&] { return slots[i].has_value(); });
    ItemRun r = std::move(*slots[i]);
    slots[i].reset();
    lock.unlock();
    if (!done(i, std::move(r))) {
      std::lock_guard<std::mutex> stop_lock(m);
      stop = true;
      break;
    }
  }
  for (std::thread& w : workers)
    w.join();
}

}  // namespace construe::eval
