// `ecg compare RUN_A RUN_B [--db FILE] [--task NAME]`: the items that broke and got fixed
// between two stored runs, and those whose number of analyses, best cost or time changed;
// `--list` lists the stored runs. With --task, only that task's runs count (`last` is its
// newest). See docs/eval.md.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "common.hpp"
#include "construe/eval/compare.hpp"
#include "construe/store/store.hpp"
#include "tasks.hpp"

namespace construe::cli {
namespace {

namespace po = boost::program_options;

// The task a run was made for: `ecg eval` stores it with the options; a run stored before
// tasks were named is the robot's.
std::string task_of(const store::RunInfo& r) {
  const nlohmann::json o = nlohmann::json::parse(r.options_json, nullptr, false);
  const nlohmann::json* task = o.is_object() && o.contains("task") ? &o["task"] : nullptr;
  return task && task->is_string() ? task->get<std::string>() : std::string(kDefaultTask);
}

// The stored runs of the task (all of them for ""), newest last.
Result<std::vector<store::RunInfo>, Error> runs_of(store::Store& db, const std::string& task) {
  auto runs = store::list_runs(db);
  if (!runs) return runs.error();
  std::vector<store::RunInfo> out = std::move(runs).value();
  std::erase_if(out, [&](const store::RunInfo& r) { return !task.empty() && task_of(r) != task; });
  std::sort(out.begin(), out.end(),
            [](const store::RunInfo& a, const store::RunInfo& b) { return a.id < b.id; });
  return out;
}

// How many runs before the newest "last" (0) or "last~N" (N) is; none for another spec.
std::optional<std::size_t> runs_back(const std::string& spec) {
  if (spec == "last") return 0;
  if (spec.rfind("last~", 0) != 0) return std::nullopt;
  const std::string n = spec.substr(5);
  if (n.empty() || n.size() > 9 ||
      !std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return static_cast<std::size_t>(std::stoul(n));
}

// With a task, "last" and "last~N" count its runs only, and a run named by its number must
// be one of them; without one, every run counts.
Result<std::int64_t, Error> resolve_in_task(store::Store& db, const std::string& spec,
                                            const std::string& task) {
  const std::optional<std::size_t> back = runs_back(spec);
  if (task.empty() || !back) {
    auto id = store::resolve_run(db, spec);
    if (!id || task.empty()) return id;
    auto run = store::load_run(db, id.value());
    if (!run) return run.error();
    if (task_of(run.value()) != task)
      return Error{"run " + spec + " is a run of the task " + task_of(run.value()) + ", not " +
                   task};
    return id;
  }
  auto runs = runs_of(db, task);
  if (!runs) return runs.error();
  const std::vector<store::RunInfo>& all = runs.value();
  if (*back >= all.size())
    return Error{"there is no run '" + spec + "' of the task " + task + " in the database"};
  return all[all.size() - 1 - *back].id;
}

int list(store::Store& db, const std::string& task) {
  auto runs = runs_of(db, task);
  if (!runs) return std::cerr << "ecg compare: " << runs.error().message << '\n', 2;
  std::printf("%-5s %-20s %-10s %-7s %-10s %-12s %s\n", "run", "started", "state", "items", "task",
              "table", "corpora");
  for (const store::RunInfo& r : runs.value()) {
    std::string corpora;
    for (const std::string& c : r.corpora)
      corpora += (corpora.empty() ? "" : " ") + c;
    std::printf("%-5lld %-20s %-10s %-7lld %-10s %-12s %s\n", static_cast<long long>(r.id),
                r.started.c_str(), r.complete ? "complete" : "incomplete",
                static_cast<long long>(r.items_done), task_of(r).c_str(),
                r.table_checksum.substr(0, 12).c_str(), corpora.c_str());
  }
  return 0;
}

}  // namespace

int run_compare(Args args) {
  std::string db_path = "eval.sqlite", task;
  bool list_runs = false;
  eval::CompareOptions options;
  po::options_description opts("options");
  opts.add_options()("help,h", "print this help")("db", po::value(&db_path)->default_value(db_path),
                                                  "the SQLite result store")(
      "list", po::bool_switch(&list_runs), "list the stored runs")(
      "task", po::value(&task),
      "only the runs of this task (robot, solitaire; default: every run)")(
      "time-ratio", po::value(&options.time_ratio)->default_value(options.time_ratio),
      "report items whose time grew or shrank by this factor")(
      "min-time-us", po::value(&options.min_time_us)->default_value(options.min_time_us),
      "... and by at least this many microseconds");
  std::vector<std::string> runs;
  if (int rc = parse_args(args, opts, runs,
                          "ecg compare RUN_A RUN_B [--db FILE] [--task NAME] | ecg compare --list");
      rc >= 0) {
    return rc;
  }
  if (!task.empty()) {
    if (auto known = find_task(task); !known)
      return std::cerr << "ecg compare: " << known.error().message << '\n', 2;
  }
  auto st = store::read_store(db_path);
  if (!st) return std::cerr << "ecg compare: " << st.error().message << '\n', 2;
  if (list_runs) return list(st.value(), task);
  if (runs.size() != 2) {
    std::cerr << "ecg compare: give two runs (numbers, last, last~N)\n";
    return 2;
  }
  store::RunInfo info[2];
  std::vector<store::ItemRecord> items[2];
  for (int k = 0; k < 2; ++k) {
    auto id = resolve_in_task(st.value(), runs[static_cast<std::size_t>(k)], task);
    if (!id) return std::cerr << "ecg compare: " << id.error().message << '\n', 2;
    auto run = store::load_run(st.value(), id.value());
    auto recs = store::load_items(st.value(), id.value());
    if (!run || !recs)
      return std::cerr << "ecg compare: " << (run ? recs.error() : run.error()).message << '\n', 2;
    info[k] = run.value();
    items[k] = std::move(recs).value();
  }
  const eval::Comparison c = eval::compare_runs(items[0], items[1], options);
  std::cout << eval::format_comparison(c, info[0], info[1]);
  return c.broke.empty() ? 0 : 1;
}

}  // namespace construe::cli
