// `ecg compare RUN_A RUN_B [--db FILE]`: the items that broke and got fixed between two
// stored runs, and those whose number of analyses, best cost or time changed; `--list`
// lists the stored runs. See docs/eval.md.
#include <cstdio>
#include <iostream>

#include "common.hpp"
#include "construe/eval/compare.hpp"
#include "construe/store/store.hpp"

namespace construe::cli {
namespace {

namespace po = boost::program_options;

int list(store::Store& db) {
  auto runs = store::list_runs(db);
  if (!runs) return std::cerr << "ecg compare: " << runs.error().message << '\n', 2;
  std::printf("%-5s %-20s %-10s %-7s %-12s %s\n", "run", "started", "state", "items", "table",
              "corpora");
  for (const store::RunInfo& r : runs.value()) {
    std::string corpora;
    for (const std::string& c : r.corpora)
      corpora += (corpora.empty() ? "" : " ") + c;
    std::printf("%-5lld %-20s %-10s %-7lld %-12s %s\n", static_cast<long long>(r.id),
                r.started.c_str(), r.complete ? "complete" : "incomplete",
                static_cast<long long>(r.items_done), r.table_checksum.substr(0, 12).c_str(),
                corpora.c_str());
  }
  return 0;
}

}  // namespace

int run_compare(Args args) {
  std::string db_path = "eval.sqlite";
  bool list_runs = false;
  eval::CompareOptions options;
  po::options_description opts("options");
  opts.add_options()("help,h", "print this help")("db", po::value(&db_path)->default_value(db_path),
                                                  "the SQLite result store")(
      "list", po::bool_switch(&list_runs), "list the stored runs")(
      "time-ratio", po::value(&options.time_ratio)->default_value(options.time_ratio),
      "report items whose time grew or shrank by this factor")(
      "min-time-us", po::value(&options.min_time_us)->default_value(options.min_time_us),
      "... and by at least this many microseconds");
  std::vector<std::string> runs;
  if (int rc =
          parse_args(args, opts, runs, "ecg compare RUN_A RUN_B [--db FILE] | ecg compare --list");
      rc >= 0) {
    return rc;
  }
  auto st = store::open_store(db_path);
  if (!st) return std::cerr << "ecg compare: " << st.error().message << '\n', 2;
  if (list_runs) return list(st.value());
  if (runs.size() != 2) {
    std::cerr << "ecg compare: give two runs (numbers, last, last~N)\n";
    return 2;
  }
  store::RunInfo info[2];
  std::vector<store::ItemRecord> items[2];
  for (int k = 0; k < 2; ++k) {
    auto id = store::resolve_run(st.value(), runs[static_cast<std::size_t>(k)]);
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
