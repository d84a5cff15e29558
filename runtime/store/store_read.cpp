// Reading runs and results back: for the summary, `ecg compare` and `--resume`.
#include <map>
#include <nlohmann/json.hpp>

#include "construe/store/store.hpp"

namespace construe::store {
namespace {

constexpr const char* kRunColumns =
    "SELECT id, started, finished, complete, table_path, table_checksum, table_source_hash, "
    "git_revision, corpora, options, items_selected, "
    "(SELECT COUNT(*) FROM run_items WHERE run_items.run_id = runs.id) FROM runs";

RunInfo read_run(const sql::Statement& q) {
  RunInfo r;
  r.id = q.integer(0);
  r.started = q.text(1);
  r.finished = q.text(2);
  r.complete = q.integer(3) != 0;
  r.table_path = q.text(4);
  r.table_checksum = q.text(5);
  r.table_source_hash = q.text(6);
  r.git_revision = q.text(7);
  auto corpora = nlohmann::json::parse(q.text(8), nullptr, false);
  if (corpora.is_array()) {
    for (const auto& c : corpora) {
      if (c.is_string()) r.corpora.push_back(c.get<std::string>());
    }
  }
  r.options_json = q.text(9);
  r.items_selected = q.integer(10);
  r.items_done = q.integer(11);
  return r;
}

std::optional<std::int64_t> opt_int(const sql::Statement& q, int col) {
  if (q.is_null(col)) return std::nullopt;
  return q.integer(col);
}

StageRecord read_stage(const sql::Statement& q) {
  StageRecord r;
  r.turn = q.integer(1);
  r.stage = q.text(2);
  r.checks = q.integer(3);
  r.failed = q.integer(4);
  r.why = q.text(5);
  r.time_us = q.real(6);
  r.ok = opt_int(q, 7);
  r.partial = opt_int(q, 8);
  if (!q.is_null(9)) r.cost = q.real(9);
  r.analyses = opt_int(q, 10);
  r.ntuple = q.text(11);
  r.status = q.text(12);
  r.reply = q.text(13);
  r.world = q.text(14);
  return r;
}

ItemRecord read_item(const sql::Statement& r) {
  ItemRecord item;
  item.file = r.text(1);
  item.name = r.text(2);
  item.line = r.integer(3);
  item.ordinal = r.integer(4);
  item.tags = r.text(5);
  item.input = r.text(6);
  item.verdict = parse_verdict(r.text(7)).value_or(Verdict::fail);
  item.why = r.text(8);
  item.time_us = r.real(9);
  return item;
}

// Stage results of a run by item id, in (turn, stage order) order.
Result<std::map<std::int64_t, std::vector<StageRecord>>, Error> load_stages(Store& s,
                                                                            std::int64_t run) {
  auto q = s.db.prepare(
      "SELECT item_id, turn, stage, checks, failed, why, time_us, ok, partial, cost, analyses, "
      "ntuple, "
      "status, reply, world FROM results WHERE run_id = ? ORDER BY item_id, turn, "
      "CASE stage WHEN 'analysis' THEN 0 WHEN 'semspec' THEN 1 WHEN 'ntuple' THEN 2 "
      "WHEN 'solver' THEN 3 ELSE 4 END");
  if (!q) return q.error();
  q.value().bind(1, run);
  std::map<std::int64_t, std::vector<StageRecord>> out;
  auto rows = q.value().each_row(
      [&](const sql::Statement& r) { out[r.integer(0)].push_back(read_stage(r)); });
  if (!rows) return rows.error();
  return out;
}

}  // namespace

Result<RunInfo, Error> load_run(Store& s, std::int64_t run) {
  auto q = s.db.prepare(std::string(kRunColumns) + " WHERE id = ?");
  if (!q) return q.error();
  q.value().bind(1, run);
  auto row = q.value().step();
  if (!row) return row.error();
  if (!row.value()) return Error{"there is no run " + std::to_string(run) + " in the database"};
  return read_run(q.value());
}

Result<std::vector<RunInfo>, Error> list_runs(Store& s) {
  auto q = s.db.prepare(std::string(kRunColumns) + " ORDER BY id");
  if (!q) return q.error();
  std::vector<RunInfo> out;
  auto rows = q.value().each_row([&](const sql::Statement& r) { out.push_back(read_run(r)); });
  if (!rows) return rows.error();
  return out;
}

Result<std::vector<ItemRecord>, Error> load_items(Store& s, std::int64_t run) {
  auto stages = load_stages(s, run);
  if (!stages) return stages.error();
  auto q = s.db.prepare(
      "SELECT items.id, file, name, line, ordinal, tags, input, verdict, why, time_us FROM "
      "run_items "
      "JOIN items ON items.id = run_items.item_id WHERE run_id = ? ORDER BY ordinal");
  if (!q) return q.error();
  q.value().bind(1, run);
  std::vector<ItemRecord> out;
  auto rows = q.value().each_row([&](const sql::Statement& r) {
    ItemRecord item = read_item(r);
    if (auto it = stages.value().find(r.integer(0)); it != stages.value().end())
      item.stages = std::move(it->second);
    out.push_back(std::move(item));
  });
  if (!rows) return rows.error();
  return out;
}

Result<std::int64_t, Error> resolve_run(Store& s, const std::string& spec) {
  std::int64_t back = -1;
  if (spec == "last") {
    back = 0;
  } else if (spec.rfind("last~", 0) == 0) {
    try {
      back = std::stoll(spec.substr(5));
    } catch (...) {
      return Error{"cannot read the run '" + spec + "' (a number, last or last~N)"};
    }
  }
  if (back < 0) {
    std::size_t used = 0;
    std::int64_t id = 0;
    try {
      id = std::stoll(spec, &used);
    } catch (...) {
      used = 0;
    }
    if (used != spec.size() || spec.empty())
      return Error{"cannot read the run '" + spec + "' (a number, last or last~N)"};
    if (auto r = load_run(s, id); !r) return r.error();
    return id;
  }
  auto q = s.db.prepare("SELECT id FROM runs ORDER BY id DESC LIMIT 1 OFFSET ?");
  if (!q) return q.error();
  q.value().bind(1, back);
  auto row = q.value().step();
  if (!row) return row.error();
  if (!row.value()) return Error{"there is no run '" + spec + "' in the database"};
  return q.value().integer(0);
}

}  // namespace construe::store
