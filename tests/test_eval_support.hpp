// Helpers of the corpus-tool tests (test_eval.cpp, test_coverage.cpp): running build/bin/ecg
// and ecgc as processes in temporary folders, reading what `ecg eval` prints, counting a
// corpus independently of the tools, and reading the SQLite store through its C API.
#pragma once

#include <catch2/catch.hpp>

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "construe/build_info.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace eval_test {

namespace fs = std::filesystem;
using nlohmann::json;

using test_support::binary;

inline fs::path source(const std::string& rel) {
  return fs::path(CONSTRUE_SOURCE_DIR) / rel;
}

using test_support::TempDir;

using test_support::slurp;

using test_support::write_file;

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

using test_support::Ran;

// Runs PROGRAM ARGS with stdout and stderr captured (and stdin from the file `input` when
// given).
inline Ran run(const fs::path& program, const std::vector<std::string>& args, const TempDir&,
               const std::string& input = "") {
  REQUIRE(fs::exists(program));
  return test_support::run(program, args, input.empty() ? std::string() : slurp(input));
}

inline Ran ecg(const std::vector<std::string>& args, const TempDir& dir,
               const std::string& input = "") {
  return run(binary("ecg"), args, dir, input);
}

// ---- what `ecg eval` prints ---------------------------------------------------------------

struct Totals {
  long passed = -1, failed = -1;
};

// "N passed, M failed" (possibly followed by skipped / expected failures in parentheses).
inline std::optional<Totals> summary(const std::string& out) {
  static const std::regex re(R"(^(\d+) passed, (\d+) failed( \(.*\))?$)");
  std::optional<Totals> found;
  for (const std::string& l : lines_of(out)) {
    std::smatch m;
    if (std::regex_match(l, m, re)) found = Totals{std::stol(m[1]), std::stol(m[2])};
  }
  return found;
}

struct RunLine {
  long items = -1;
  double seconds = 0, per_second = 0;
  long run = -1;
};

// "238 items run in 4.38 s (54.4 items/s); run 1 stored in FILE"
inline std::optional<RunLine> run_line(const std::string& out) {
  static const std::regex re(
      R"(^(\d+) items run in ([0-9.]+) s \(([0-9.]+) items/s\); run (\d+) stored in .*$)");
  for (const std::string& l : lines_of(out)) {
    std::smatch m;
    if (std::regex_match(l, m, re))
      return RunLine{std::stol(m[1]), std::stod(m[2]), std::stod(m[3]), std::stol(m[4])};
  }
  return std::nullopt;
}

struct StageRow {
  long checks = 0, failed = 0, turns = 0;
  std::string us_per_turn;
};

// The per-stage table: "analysis  286  0  281  41.6  147.9".
inline std::map<std::string, StageRow> stage_table(const std::string& out) {
  static const std::regex re(
      R"(^(analysis|semspec|ntuple|solver|world) +(\d+) +(\d+) +(\d+) +(\S+) +(\S+)$)");
  std::map<std::string, StageRow> rows;
  for (const std::string& l : lines_of(out)) {
    std::smatch m;
    if (std::regex_match(l, m, re))
      rows[m[1]] = StageRow{std::stol(m[2]), std::stol(m[3]), std::stol(m[4]), m[6]};
  }
  return rows;
}

// The items a FAIL line names, as "PATH:LINE: NAME".
inline std::set<std::string> fail_lines(const std::string& out) {
  std::set<std::string> items;
  for (const std::string& l : lines_of(out)) {
    if (l.rfind("FAIL ", 0) == 0) items.insert(l.substr(5));
  }
  return items;
}

// One section of `ecg compare`'s report ("passed in A, fail in B: 3" and its item lines).
inline std::optional<std::set<std::string>> compare_section(const std::string& out,
                                                            const std::string& title) {
  const std::vector<std::string> lines = lines_of(out);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(title + ": ", 0) != 0) continue;
    const long n = std::stol(lines[i].substr(title.size() + 2));
    std::set<std::string> items;
    for (std::size_t j = i + 1; j < lines.size() && lines[j].rfind("  ", 0) == 0; ++j) {
      if (lines[j].rfind("      ", 0) != 0) items.insert(lines[j].substr(2));
    }
    if (static_cast<long>(items.size()) != n) return std::nullopt;
    return items;
  }
  return std::nullopt;
}

// ---- the corpus, counted independently of the tools ----------------------------------------

struct CorpusCounts {
  long items = 0, skipped = 0, xfail = 0, turns = 0;
  std::map<std::string, long> checks;  // by stage
  std::vector<std::string> utterances;
};

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

inline void count_file(const fs::path& file, CorpusCounts& c) {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"analysis:", "analysis"}, {"cxn:", "analysis"},       {"unknown:", "analysis"},
      {"fact:", "semspec"},      {"ntuple-file:", "ntuple"}, {"ntuple:", "ntuple"},
      {"status:", "solver"},     {"reply:", "solver"},       {"reply~", "solver"},
      {"world:", "world"},       {"state:", "world"}};
  for (const std::string& raw : lines_of(slurp(file))) {
    const std::string l = trim(raw);
    if (l.empty() || l[0] == '#') continue;
    if (l.rfind("=== ", 0) == 0) {
      ++c.items;
    } else if (l.rfind(":skip", 0) == 0) {
      ++c.skipped;
    } else if (l.rfind(":expected-failure", 0) == 0) {
      ++c.xfail;
    } else if (l.rfind("> ", 0) == 0) {
      ++c.turns;
      c.utterances.push_back(trim(l.substr(2)));
    } else {
      for (const auto& [key, stage] : keys) {
        if (l.rfind(key, 0) == 0) {
          ++c.checks[stage];
          break;
        }
      }
    }
  }
}

inline CorpusCounts count_corpus(const fs::path& path) {
  CorpusCounts c;
  std::vector<fs::path> files;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::directory_iterator(path)) {
      if (e.path().extension() == ".corpus") files.push_back(e.path());
    }
  } else {
    files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files)
    count_file(f, c);
  return c;
}

// ---- the SQLite store, read through the C API --------------------------------------------

class Sql {
 public:
  explicit Sql(const std::string& file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
      error_ = db_ ? sqlite3_errmsg(db_) : "cannot open";
      return;
    }
    sqlite3_busy_timeout(db_, 5000);
  }
  ~Sql() { sqlite3_close(db_); }
  Sql(const Sql&) = delete;
  Sql& operator=(const Sql&) = delete;
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // Every row, every column as text ("NULL" for a null); nullopt on an error.
  std::optional<std::vector<std::vector<std::string>>> try_rows(const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      error_ = sqlite3_errmsg(db_);
      return std::nullopt;
    }
    std::vector<std::vector<std::string>> out;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(st); ++i) {
        const unsigned char* t = sqlite3_column_text(st, i);
        row.emplace_back(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      out.push_back(std::move(row));
    }
    const bool done = rc == SQLITE_DONE;
    if (!done) error_ = sqlite3_errmsg(db_);
    sqlite3_finalize(st);
    if (!done) return std::nullopt;
    error_.clear();
    return out;
  }
  std::vector<std::vector<std::string>> rows(const std::string& sql) {
    auto r = try_rows(sql);
    INFO(sql << ": " << error_);
    REQUIRE(r.has_value());
    return *r;
  }
  std::string text(const std::string& sql) {
    auto r = rows(sql);
    INFO(sql);
    REQUIRE(r.size() == 1);
    REQUIRE(r[0].size() == 1);
    return r[0][0];
  }
  long integer(const std::string& sql) { return std::stol(text(sql)); }

 private:
  sqlite3* db_ = nullptr;
  std::string error_;
};

inline std::string S(long v) {
  return std::to_string(v);
}

// What the store holds about one finished run, checked against the corpus itself.
inline void check_stored_run(const std::string& db_file, long run, const CorpusCounts& want,
                             const std::string& table_suffix, const fs::path& corpus,
                             const std::string& out) {
  Sql db(db_file);
  REQUIRE(db.ok());
  CHECK(db.text("PRAGMA integrity_check") == "ok");
  const auto info = db.rows(
      "SELECT complete, finished IS NOT NULL, items_selected, table_path, corpora, "
      "table_checksum FROM runs WHERE id = " +
      S(run));
  REQUIRE(info.size() == 1);
  CHECK(info[0][0] == "1");
  CHECK(info[0][1] == "1");
  CHECK(std::stol(info[0][2]) == want.items);
  CHECK(fs::path(info[0][3]).filename().string() == table_suffix);
  CHECK(json::parse(info[0][4]).dump() ==
        json::array({fs::absolute(corpus).lexically_normal().string()}).dump());
  CHECK(info[0][5].size() == 16);  // the table's checksum, in hex
  // The revision is the build's (fixed at configure time), NULL when it is unknown.
  const std::string revision = db.text("SELECT git_revision FROM runs WHERE id = " + S(run));
  CHECK(revision == (std::string(construe::kBuildRevision).empty()
                         ? std::string("NULL")
                         : std::string(construe::kBuildRevision)));
  const std::string in_run = " WHERE run_id = " + S(run);
  CHECK(db.integer("SELECT COUNT(*) FROM run_items" + in_run) == want.items);
  CHECK(db.integer("SELECT COUNT(*) FROM run_items" + in_run + " AND verdict = 'pass'") ==
        want.items - want.skipped - want.xfail);
  CHECK(db.integer("SELECT COUNT(DISTINCT ordinal) FROM run_items" + in_run) == want.items);
  // Each item is a row of `items` (file and name), in the corpus folder.
  CHECK(db.integer("SELECT COUNT(DISTINCT items.id) FROM run_items JOIN items ON items.id = "
                   "run_items.item_id" +
                   in_run + " AND items.file LIKE " + "'" +
                   fs::absolute(corpus).lexically_normal().string() + "/%.corpus'") == want.items);
  // Every expectation line of the corpus is one check of its stage; none failed but those of
  // the :expected-failure items, which the printed table counts too.
  const std::map<std::string, StageRow> printed = stage_table(out);
  const std::string xfail_items =
      "item_id IN (SELECT item_id FROM run_items" + in_run + " AND verdict = 'xfail')";
  for (const char* stage : {"analysis", "semspec", "ntuple", "solver", "world"}) {
    INFO("stage " << stage);
    const std::string where = in_run + " AND stage = '" + stage + "'";
    const long checks = db.integer("SELECT TOTAL(checks) FROM results" + where);
    const long expected = want.checks.count(stage) ? want.checks.at(stage) : 0;
    CHECK(checks == expected);
    CHECK(db.integer("SELECT TOTAL(failed) FROM results" + where + " AND NOT " + xfail_items) == 0);
    CHECK(db.integer("SELECT COUNT(*) FROM results" + where + " AND pass = 0 AND NOT " +
                     xfail_items) == 0);
    REQUIRE(printed.count(stage));
    CHECK(printed.at(stage).checks == checks);
    CHECK(printed.at(stage).failed ==
          db.integer("SELECT TOTAL(failed) FROM results" + where + " AND " + xfail_items));
    CHECK(printed.at(stage).turns == db.integer("SELECT COUNT(*) FROM results" + where));
  }
  // One analysis and one n-tuple row per utterance (world mode all: a solver row too).
  for (const char* stage : {"analysis", "ntuple", "solver"}) {
    INFO("stage " << stage);
    CHECK(db.integer("SELECT COUNT(*) FROM results" + in_run + " AND stage = '" + stage + "'") ==
          want.turns);
  }
  // Per item: as many analysis rows as the item has utterances (input joins them by " | ").
  CHECK(db.integer("SELECT COUNT(*) FROM run_items ri" + in_run +
                   " AND (SELECT COUNT(*) FROM results r WHERE r.run_id = ri.run_id AND "
                   "r.item_id = ri.item_id AND r.stage = 'analysis') != "
                   "(LENGTH(input) - LENGTH(REPLACE(input, ' | ', ''))) / 3 + 1") == 0);
  // The stored observations: the analysis counts, the n-tuple as JSON, the solver's status.
  CHECK(db.integer("SELECT COUNT(*) FROM results" + in_run +
                   " AND stage = 'analysis' AND (ok IS NULL OR analyses IS NULL)") == 0);
  for (const auto& row : db.rows("SELECT ntuple FROM results" + in_run + " AND stage = 'ntuple'")) {
    const json j = json::parse(row[0], nullptr, false);
    CHECK(j.is_object());
    CHECK(j.contains("predicate_type"));
  }
  CHECK(db.integer("SELECT COUNT(*) FROM results" + in_run +
                   " AND stage = 'solver' AND status NOT IN "
                   "('done', 'answered', 'clarify', 'refused', 'error')") == 0);
}

}  // namespace eval_test
