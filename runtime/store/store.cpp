#include "construe/store/store.hpp"

#include <ctime>
#include <nlohmann/json.hpp>

namespace construe::store {
namespace {

// The schema; docs/eval.md explains every column. Statements are idempotent so that
// opening an existing file is the same call as creating one.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS schema_info (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  id                INTEGER PRIMARY KEY,
  started           TEXT NOT NULL,
  finished          TEXT,
  complete          INTEGER NOT NULL DEFAULT 0 CHECK (complete IN (0, 1)),
  table_path        TEXT NOT NULL,
  table_checksum    TEXT NOT NULL,
  table_source_hash TEXT NOT NULL,
  git_revision      TEXT,
  corpora           TEXT NOT NULL,
  options           TEXT NOT NULL,
  items_selected    INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS items (
  id   INTEGER PRIMARY KEY,
  file TEXT NOT NULL,
  name TEXT NOT NULL,
  UNIQUE (file, name)
);
CREATE TABLE IF NOT EXISTS run_items (
  run_id   INTEGER NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  item_id  INTEGER NOT NULL REFERENCES items (id),
  ordinal  INTEGER NOT NULL,
  line     INTEGER NOT NULL,
  tags     TEXT NOT NULL,
  input    TEXT NOT NULL,
  verdict  TEXT NOT NULL CHECK (verdict IN ('pass', 'fail', 'skip', 'xfail', 'xpass')),
  why      TEXT NOT NULL,
  time_us  REAL NOT NULL,
  PRIMARY KEY (run_id, item_id)
);
CREATE TABLE IF NOT EXISTS results (
  run_id   INTEGER NOT NULL,
  item_id  INTEGER NOT NULL,
  turn     INTEGER NOT NULL,
  stage    TEXT NOT NULL CHECK (stage IN ('analysis', 'semspec', 'ntuple', 'solver', 'world')),
  checks   INTEGER NOT NULL,
  failed   INTEGER NOT NULL,
  pass     INTEGER NOT NULL CHECK (pass IN (0, 1)),
  why      TEXT NOT NULL,
  time_us  REAL NOT NULL,
  ok       INTEGER,
  partial  INTEGER,
  cost     REAL,
  analyses INTEGER,
  ntuple   TEXT,
  status   TEXT,
  reply    TEXT,
  world    TEXT,
  PRIMARY KEY (run_id, item_id, turn, stage),
  FOREIGN KEY (run_id, item_id) REFERENCES run_items (run_id, item_id) ON DELETE CASCADE
);
CREATE INDEX IF NOT EXISTS run_items_by_verdict ON run_items (run_id, verdict);
CREATE INDEX IF NOT EXISTS run_items_by_item ON run_items (item_id, run_id);
CREATE INDEX IF NOT EXISTS results_by_stage ON results (run_id, stage, pass);
CREATE INDEX IF NOT EXISTS runs_by_table ON runs (table_checksum, started);
)sql";

Result<void, Error> check_version(Store& s) {
  auto q = s.db.prepare("SELECT version FROM schema_info");
  if (!q) return q.error();
  auto row = q.value().step();
  if (!row) return row.error();
  if (!row.value()) {
    auto ins = s.db.prepare("INSERT INTO schema_info (version) VALUES (?)");
    if (!ins) return ins.error();
    return ins.value().bind(1, static_cast<std::int64_t>(kSchemaVersion)).run();
  }
  std::int64_t v = q.value().integer(0);
  if (v > kSchemaVersion) {
    return Error{"the database has schema version " + std::to_string(v) +
                 "; this ecg reads up to " + std::to_string(kSchemaVersion)};
  }
  return boost::outcome_v2::success();
}

Result<std::int64_t, Error> item_id(Store& s, const ItemRecord& item) {
  auto ins = s.db.prepare("INSERT INTO items (file, name) VALUES (?, ?) ON CONFLICT DO NOTHING");
  if (!ins) return ins.error();
  if (auto r = ins.value().bind(1, item.file).bind(2, item.name).run(); !r) return r.error();
  auto q = s.db.prepare("SELECT id FROM items WHERE file = ? AND name = ?");
  if (!q) return q.error();
  q.value().bind(1, item.file).bind(2, item.name);
  auto row = q.value().step();
  if (!row) return row.error();
  if (!row.value()) return Error{"the item " + item.name + " vanished from the store"};
  return q.value().integer(0);
}

std::optional<std::string_view> opt_text(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return std::string_view(s);
}

Result<void, Error> write_stage(sql::Statement& ins, std::int64_t run, std::int64_t item,
                                const StageRecord& r) {
  ins.bind(1, run)
      .bind(2, item)
      .bind(3, r.turn)
      .bind(4, r.stage)
      .bind(5, r.checks)
      .bind(6, r.failed);
  ins.bind(7, static_cast<std::int64_t>(r.failed == 0)).bind(8, r.why).bind(9, r.time_us);
  ins.bind(10, r.ok).bind(11, r.partial).bind(12, r.cost).bind(13, r.analyses);
  int col = 14;
  for (const std::string* s : {&r.ntuple, &r.status, &r.reply, &r.world}) {
    if (auto t = opt_text(*s)) {
      ins.bind(col, *t);
    } else {
      ins.bind_null(col);
    }
    ++col;
  }
  return ins.run();
}

}  // namespace

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::skip:
      return "skip";
    case Verdict::xfail:
      return "xfail";
    case Verdict::xpass:
      return "xpass";
  }
  return "fail";
}

std::optional<Verdict> parse_verdict(std::string_view s) {
  for (Verdict v : {Verdict::pass, Verdict::fail, Verdict::skip, Verdict::xfail, Verdict::xpass}) {
    if (to_string(v) == s) return v;
  }
  return std::nullopt;
}

std::string now_iso8601() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Result<Store, Error> open_store(const std::string& path) {
  auto db = sql::Db::open(path);
  if (!db) return db.error();
  Store s{std::move(db).value()};
  // WAL: a committed item survives the process being killed (synchronous=NORMAL only
  // risks the last commits on a power loss, not on a crash), and readers do not block it.
  for (const char* pragma :
       {"PRAGMA journal_mode = WAL", "PRAGMA synchronous = NORMAL", "PRAGMA foreign_keys = ON"}) {
    if (auto r = s.db.exec(pragma); !r) return Error{path + ": " + r.error().message};
  }
  if (auto r = s.db.exec(kSchema); !r) return Error{path + ": " + r.error().message};
  if (auto r = check_version(s); !r) return Error{path + ": " + r.error().message};
  return s;
}

Result<std::int64_t, Error> begin_run(Store& s, const RunInfo& run) {
  auto ins = s.db.prepare(
      "INSERT INTO runs (started, complete, table_path, table_checksum, table_source_hash, "
      "git_revision, "
      "corpora, options, items_selected) VALUES (?, 0, ?, ?, ?, ?, ?, ?, ?)");
  if (!ins) return ins.error();
  sql::Statement& st = ins.value();
  st.bind(1, run.started.empty() ? now_iso8601() : run.started).bind(2, run.table_path);
  st.bind(3, run.table_checksum).bind(4, run.table_source_hash);
  if (run.git_revision.empty()) {
    st.bind_null(5);
  } else {
    st.bind(5, run.git_revision);
  }
  st.bind(6, nlohmann::json(run.corpora).dump())
      .bind(7, run.options_json.empty() ? "{}" : run.options_json);
  st.bind(8, run.items_selected);
  if (auto r = st.run(); !r) return r.error();
  return s.db.last_insert_id();
}

Result<void, Error> write_item(Store& s, std::int64_t run, const ItemRecord& item) {
  auto tx = sql::Transaction::begin(s.db);
  if (!tx) return tx.error();
  auto id = item_id(s, item);
  if (!id) return id.error();
  // A result row cascades away with its item row, so a re-run item replaces the old one.
  auto del = s.db.prepare("DELETE FROM run_items WHERE run_id = ? AND item_id = ?");
  if (!del) return del.error();
  if (auto r = del.value().bind(1, run).bind(2, id.value()).run(); !r) return r.error();
  auto ins = s.db.prepare(
      "INSERT INTO run_items (run_id, item_id, ordinal, line, tags, input, verdict, why, time_us) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!ins) return ins.error();
  ins.value()
      .bind(1, run)
      .bind(2, id.value())
      .bind(3, item.ordinal)
      .bind(4, item.line)
      .bind(5, item.tags);
  ins.value()
      .bind(6, item.input)
      .bind(7, to_string(item.verdict))
      .bind(8, item.why)
      .bind(9, item.time_us);
  if (auto r = ins.value().run(); !r) return r.error();
  auto stage = s.db.prepare(
      "INSERT INTO results (run_id, item_id, turn, stage, checks, failed, pass, why, time_us, ok, "
      "partial, "
      "cost, analyses, ntuple, status, reply, world) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?, ?, ?, ?)");
  if (!stage) return stage.error();
  for (const StageRecord& r : item.stages) {
    if (auto w = write_stage(stage.value(), run, id.value(), r); !w) return w.error();
  }
  return tx.value().commit();
}

Result<void, Error> finish_run(Store& s, std::int64_t run) {
  auto up = s.db.prepare("UPDATE runs SET complete = 1, finished = ? WHERE id = ?");
  if (!up) return up.error();
  return up.value().bind(1, now_iso8601()).bind(2, run).run();
}

}  // namespace construe::store
