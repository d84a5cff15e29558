// `ecg eval`: runs corpus items end to end (analysis, SemSpec, n-tuple, solver, world),
// checks every expectation, stores the run in SQLite and prints the summary; see
// docs/eval.md.
//
//   ecg eval CORPUS... [-t TABLE|--lang en|es] [-w WORLD] [--db FILE] [--tags T,...]
//            [--match TEXT] [--update [--stages S,...]] [-j N] [--world-for all|needed] [--seed N]
//   ecg eval --resume RUN [--db FILE] [-j N]
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "common.hpp"
#include "construe/build_info.hpp"
#include "construe/eval/runner.hpp"
#include "construe/eval/snapshot.hpp"
#include "construe/eval/summary.hpp"
#include "construe/store/store.hpp"
#include "construe/world/world_file.hpp"
#include "tasks.hpp"

namespace construe::cli {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kUsage =
    "ecg eval CORPUS... [-t TABLE|--lang en|es] [-w WORLD] [--db FILE] [--tags T,...] [--update "
    "[--stages S,...]] [-j N]\n"
    "       ecg eval --resume RUN [--db FILE] [-j N]";

// What selects and runs the items: stored with the run, so that --resume does the same.
struct Selection {
  std::string task = std::string(kDefaultTask);
  std::string table, world, world_for = "needed", match;
  std::vector<std::string> corpora, tags;
  std::uint64_t seed = 1;
};

json to_json(const Selection& s) {
  return {{"task", s.task},   {"table", s.table}, {"world", s.world}, {"world_for", s.world_for},
          {"match", s.match}, {"tags", s.tags},   {"seed", s.seed}};
}

Selection from_run(const store::RunInfo& run) {
  Selection s;
  json o = json::parse(run.options_json, nullptr, false);
  if (!o.is_object()) o = json::object();
  s.task = o.value("task", std::string(kDefaultTask));
  s.table = run.table_path;
  s.world = o.value("world", "");
  s.world_for = o.value("world_for", "all");
  s.match = o.value("match", "");
  s.tags = o.value("tags", std::vector<std::string>{});
  s.seed = o.value("seed", std::uint64_t{1});
  s.corpora = run.corpora;
  return s;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::vector<std::string> split_tags(const std::vector<std::string>& given) {
  std::vector<std::string> out;
  for (const std::string& g : given) {
    std::string t;
    std::istringstream in(g);
    while (std::getline(in, t, ',')) {
      if (!t.empty()) out.push_back(t);
    }
  }
  return out;
}

bool selected(const corpus::Item& item, const Selection& s) {
  if (!s.match.empty() && item.name.find(s.match) == std::string::npos) return false;
  if (s.tags.empty()) return true;
  for (const std::string& t : s.tags) {
    if (item.has_tag(t)) return true;
  }
  return false;
}

struct Loaded {
  std::vector<corpus::Item> items;  // the selected ones, in corpus order
};

std::optional<Loaded> load_items(const Selection& s) {
  Loaded out;
  for (const std::string& path : s.corpora) {
    auto c = corpus::read_corpus(path);
    if (!c) {
      std::cerr << "ecg eval: " << c.error().message << '\n';
      return std::nullopt;
    }
    for (corpus::Item& i : c.value().items) {
      if (selected(i, s)) out.items.push_back(std::move(i));
    }
  }
  if (out.items.empty()) std::cerr << "ecg eval: no item is selected\n";
  if (out.items.empty()) return std::nullopt;
  return out;
}

std::optional<world::WorldSpec> load_world_spec(const std::string& file) {
  auto spec = world::load_world(file.empty() ? world::default_world_path(executable_dir())
                                             : fs::path(file));
  if (!spec) {
    std::cerr << spec.error().text() << '\n';
    return std::nullopt;
  }
  return spec.value();
}

struct Plan {
  Selection sel;
  std::string db = "eval.sqlite", resume;
  int jobs = 0;
  bool update = false;
  std::string stages = "all";  // what --update rewrites
};

int parse(Args args, Plan& p) {
  po::options_description opts("options");
  TableOptions table_opts;
  std::vector<std::string> tags;
  opts.add_options()("help,h", "print this help");
  add_table_options(opts, table_opts);
  opts.add_options()("world,w", po::value(&p.sel.world),
                     "world file (default: share/worlds/default.json)")(
      "db", po::value(&p.db)->default_value(p.db),
      "the SQLite result store (':memory:' keeps nothing)")(
      "tags", po::value(&tags)->composing(), "only items with one of these tags (comma separated)")(
      "match", po::value(&p.sel.match), "only items whose name contains this text")(
      "update", po::bool_switch(&p.update),
      "rewrite the selected items' expectations from this run")(
      "stages", po::value(&p.stages)->default_value(p.stages),
      "what --update rewrites: all, or some of analysis,semspec,ntuple,solver,world")(
      "resume", po::value(&p.resume),
      "finish an interrupted run (its corpora and options are stored)")(
      "jobs,j", po::value(&p.jobs)->default_value(0), "worker threads (0: every core)")(
      "world-for", po::value(&p.sel.world_for)->default_value("needed"),
      "needed: only items with status/reply/world lines run with the solver and a world; "
      "all: every item does")("seed", po::value(&p.sel.seed)->default_value(1),
                              "the solver's generator for indefinite descriptions");
  if (int rc = parse_args(args, opts, p.sel.corpora, kUsage); rc >= 0) return rc;
  // Every task runs; the `world:` checks are the robot's (eval/check.hpp).
  if (!check_task(table_opts, "eval")) return 2;
  p.sel.task = table_opts.task;
  p.sel.tags = split_tags(tags);
  if (p.sel.world_for != "all" && p.sel.world_for != "needed") {
    std::cerr << "ecg eval: --world-for is all or needed\n";
    return 2;
  }
  if (p.resume.empty() == p.sel.corpora.empty()) {
    std::cerr << "ecg eval: give corpora, or --resume RUN alone\nusage: " << kUsage << '\n';
    return 2;
  }
  if (!eval::parse_update_stages(p.stages)) {
    std::cerr << "ecg eval: --stages takes all or a list of analysis,semspec,ntuple,solver,world\n";
    return 2;
  }
  if (p.update && !p.resume.empty()) {
    std::cerr << "ecg eval: --update needs a fresh run, not --resume\n";
    return 2;
  }
  for (const std::string& c : p.sel.corpora) {
    // The store and the reports keep paths as JSON text, which is UTF-8.
    if (std::string bad = not_utf8(c); !bad.empty()) {
      std::cerr << "ecg eval: the corpus path " << bad << "; rename the file\n";
      return 2;
    }
  }
  for (std::string& c : p.sel.corpora)
    c = fs::absolute(c).lexically_normal().string();
  if (p.resume.empty()) {
    p.sel.table = table_opts.table.empty() ? default_table_path(table_opts.lang, table_opts.task)
                                           : table_opts.table;
    p.sel.table = fs::absolute(p.sel.table).lexically_normal().string();
    if (!p.sel.world.empty()) p.sel.world = fs::absolute(p.sel.world).lexically_normal().string();
  }
  if (p.update)
    p.sel.world_for = "all";  // a snapshot records the solver's and the world's part too
  return -1;
}

}  // namespace

int run_eval(Args args) {
  Plan plan;
  if (int rc = parse(args, plan); rc >= 0) return rc;
  auto st = store::open_store(plan.db);
  if (!st) return std::cerr << "ecg eval: " << st.error().message << '\n', 2;
  store::Store& db = st.value();
  std::int64_t run_id = 0;
  std::set<std::pair<std::string, std::string>> done;
  if (!plan.resume.empty()) {
    auto id = store::resolve_run(db, plan.resume);
    auto run = id ? store::load_run(db, id.value()) : Result<store::RunInfo, Error>(id.error());
    auto items = id ? store::load_items(db, id.value())
                    : Result<std::vector<store::ItemRecord>, Error>(id.error());
    if (!run || !items)
      return std::cerr << "ecg eval: " << (run ? items.error() : run.error()).message << '\n', 2;
    run_id = id.value();
    plan.sel = from_run(run.value());
    for (const store::ItemRecord& r : items.value())
      done.emplace(r.file, r.name);
  }
  TableOptions topts;
  topts.table = plan.sel.table;
  auto table = open_table(topts, "eval");
  auto task = find_task(plan.sel.task);
  if (!task) return std::cerr << "ecg eval: " << task.error().message << '\n', 2;
  // The robot's world is read here (its checks need it); another task's state by the task.
  const bool robot = plan.sel.task == kDefaultTask;
  auto spec =
      robot ? load_world_spec(plan.sel.world) : std::optional<world::WorldSpec>{world::WorldSpec{}};
  app::Factory factory;
  if (!robot) {
    const fs::path state = plan.sel.world.empty() ? task.value()->default_state(executable_dir())
                                                  : fs::path(plan.sel.world);
    auto opened = task.value()->open(state, plan.sel.seed);
    if (!opened) return std::cerr << "ecg eval: " << opened.error().message << '\n', 2;
    factory = std::move(opened).value();
  }
  auto loaded = load_items(plan.sel);
  if (!table || !spec || !loaded) return 2;
  if (run_id != 0) {
    auto run = store::load_run(db, run_id);
    if (run && run.value().table_checksum != hex(table->checksum())) {
      std::cerr << "ecg eval: the table " << plan.sel.table << " changed since run " << run_id
                << "; not resuming\n";
      return 2;
    }
  } else {
    store::RunInfo info;
    info.table_path = plan.sel.table;
    info.table_checksum = hex(table->checksum());
    info.table_source_hash = hex(table->source_hash());
    info.git_revision = construe::kBuildRevision;
    info.corpora = plan.sel.corpora;
    info.options_json = to_json(plan.sel).dump();
    info.items_selected = static_cast<std::int64_t>(loaded->items.size());
    auto id = store::begin_run(db, info);
    if (!id) return std::cerr << "ecg eval: " << id.error().message << '\n', 2;
    run_id = id.value();
  }
  std::vector<const corpus::Item*> todo;
  std::vector<std::int64_t> ordinals;
  for (std::size_t i = 0; i < loaded->items.size(); ++i) {
    if (done.count({loaded->items[i].file, loaded->items[i].name})) continue;
    todo.push_back(&loaded->items[i]);
    ordinals.push_back(static_cast<std::int64_t>(i));
  }
  eval::Config config;
  config.table = &*table;
  config.factory = std::move(factory);
  config.world = *spec;
  config.world_mode =
      plan.sel.world_for == "needed" ? eval::WorldMode::needed : eval::WorldMode::always;
  config.seed = plan.sel.seed;
  config.jobs = plan.jobs;
  std::vector<eval::ItemRun> kept;
  std::size_t failed = 0;
  std::optional<Error> write_error;
  eval::Progress progress(todo.size());
  const auto t0 = std::chrono::steady_clock::now();
  eval::run_items(config, todo, ordinals, [&](std::size_t i, eval::ItemRun&& r) {
    failed += r.record.verdict == store::Verdict::fail || r.record.verdict == store::Verdict::xpass;
    if (auto w = store::write_item(db, run_id, r.record); !w) {
      write_error = w.error();
      return false;
    }
    if (plan.update) kept.push_back(std::move(r));
    progress.update(i + 1, failed);
    return true;
  });
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (write_error) return std::cerr << "ecg eval: " << write_error->message << '\n', 2;
  if (auto f = store::finish_run(db, run_id); !f)
    return std::cerr << "ecg eval: " << f.error().message << '\n', 2;
  auto records = store::load_items(db, run_id);
  if (!records) return std::cerr << "ecg eval: " << records.error().message << '\n', 2;
  const eval::Totals totals = eval::totals(records.value());
  std::cout << eval::format_failures(records.value()) << eval::format_stage_table(records.value());
  std::printf("%zu items run in %.2f s (%.1f items/s); run %lld stored in %s\n", todo.size(),
              seconds, seconds > 0 ? static_cast<double>(todo.size()) / seconds : 0.0,
              static_cast<long long>(run_id), plan.db.c_str());
  std::cout << eval::format_totals(totals) << '\n';
  if (plan.update) {
    std::vector<const eval::ItemRun*> runs;
    for (const eval::ItemRun& r : kept)
      runs.push_back(&r);
    auto report = eval::update_corpus(todo, runs, *eval::parse_update_stages(plan.stages));
    if (!report) return std::cerr << "ecg eval: " << report.error().message << '\n', 2;
    for (const std::string& n : report.value().notes)
      std::cout << n << '\n';
    std::cout << "updated " << report.value().items << " items in " << report.value().files
              << " files\n";
    return 0;
  }
  return totals.failed + totals.xpass > 0 ? 1 : 0;
}

}  // namespace construe::cli
