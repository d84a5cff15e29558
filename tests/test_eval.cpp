// The corpus tools as a user runs them (issue 9; docs/eval.md): `ecg eval` on the project's
// corpora end to end and what it stores in SQLite; a grammar with one construction removed
// and `ecg compare` naming exactly the items that broke; a run killed with SIGKILL, then
// finished with --resume; --update snapshot mode; `ecg coverage` on the ICSI compRobots
// grammar and on the project grammar, as text and as self-contained HTML; a headless
// Chromium screenshot of the HTML report. Every test runs build/bin/ecg (and ecgc) as
// processes in a temporary folder of its own.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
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

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path binary(const char* name) {
  return fs::path(CONSTRUE_BINARY_DIR) / "bin" / name;
}

fs::path source(const std::string& rel) {
  return fs::path(CONSTRUE_SOURCE_DIR) / rel;
}

// A fresh folder under the system's temporary directory, removed with its contents.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& what) {
    static int serial = 0;
    path = fs::temp_directory_path() / ("ecg_eval_test_" + std::to_string(getpid()) + "_" +
                                        std::to_string(++serial) + "_" + what);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& rel) const { return (path / rel).string(); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Ran {
  int status = -1;
  std::string out, err;
  std::string both() const { return "stdout:\n" + out + "\nstderr:\n" + err; }
};

// Runs PROGRAM ARGS with stdout and stderr captured (and stdin from `input` when given).
Ran run(const fs::path& program, const std::vector<std::string>& args, const TempDir& dir,
        const std::string& input = "") {
  REQUIRE(fs::exists(program));
  std::string command = quote(program.string());
  for (const std::string& a : args)
    command += " " + quote(a);
  const std::string out = dir / "run.out", err = dir / "run.err";
  command += " > " + quote(out) + " 2> " + quote(err);
  if (!input.empty()) command += " < " + quote(input);
  Ran r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

Ran ecg(const std::vector<std::string>& args, const TempDir& dir, const std::string& input = "") {
  return run(binary("ecg"), args, dir, input);
}

// ---- what `ecg eval` prints ---------------------------------------------------------------

struct Totals {
  long passed = -1, failed = -1;
};

// "N passed, M failed" (possibly followed by skipped / expected failures in parentheses).
std::optional<Totals> summary(const std::string& out) {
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
std::optional<RunLine> run_line(const std::string& out) {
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
std::map<std::string, StageRow> stage_table(const std::string& out) {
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
std::set<std::string> fail_lines(const std::string& out) {
  std::set<std::string> items;
  for (const std::string& l : lines_of(out)) {
    if (l.rfind("FAIL ", 0) == 0) items.insert(l.substr(5));
  }
  return items;
}

// One section of `ecg compare`'s report ("passed in A, fail in B: 3" and its item lines).
std::optional<std::set<std::string>> compare_section(const std::string& out,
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

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

void count_file(const fs::path& file, CorpusCounts& c) {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"analysis:", "analysis"}, {"cxn:", "analysis"},       {"unknown:", "analysis"},
      {"fact:", "semspec"},      {"ntuple-file:", "ntuple"}, {"ntuple:", "ntuple"},
      {"status:", "solver"},     {"reply:", "solver"},       {"reply~", "solver"},
      {"world:", "world"}};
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

CorpusCounts count_corpus(const fs::path& path) {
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
        row.push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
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

std::string S(long v) {
  return std::to_string(v);
}

// What the store holds about one finished run, checked against the corpus itself.
void check_stored_run(const std::string& db_file, long run, const CorpusCounts& want,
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
  // Every expectation line of the corpus is one check of its stage; none failed.
  const std::map<std::string, StageRow> printed = stage_table(out);
  for (const char* stage : {"analysis", "semspec", "ntuple", "solver", "world"}) {
    INFO("stage " << stage);
    const std::string where = in_run + " AND stage = '" + stage + "'";
    const long checks = db.integer("SELECT TOTAL(checks) FROM results" + where);
    const long expected = want.checks.count(stage) ? want.checks.at(stage) : 0;
    CHECK(checks == expected);
    CHECK(db.integer("SELECT TOTAL(failed) FROM results" + where) == 0);
    CHECK(db.integer("SELECT COUNT(*) FROM results" + where + " AND pass = 0") == 0);
    REQUIRE(printed.count(stage));
    CHECK(printed.at(stage).checks == checks);
    CHECK(printed.at(stage).failed == 0);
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

// ---- running ecg analyze as the oracle of which constructions an analysis uses ------------

void constructions_of(const json& node, std::set<std::string>& out) {
  if (node.contains("cxn")) out.insert(node["cxn"].get<std::string>());
  if (node.contains("children")) {
    for (const json& c : node["children"])
      constructions_of(c, out);
  }
}

// The constructions in the best analysis (or best partial cover) of each sentence.
std::set<std::string> used_by_analyses(const std::string& table,
                                       const std::vector<std::string>& sentences,
                                       const TempDir& dir) {
  std::string text;
  for (const std::string& s : sentences)
    text += s + "\n";
  const std::string input = dir / "sentences.txt";
  write_file(input, text);
  const Ran r = ecg({"analyze", "-t", table, "--n", "1"}, dir, input);
  INFO(r.err);
  REQUIRE(r.status <= 1);
  std::set<std::string> used;
  std::size_t records = 0;
  for (const std::string& l : lines_of(r.out)) {
    const json j = json::parse(l);
    ++records;
    if (j.contains("tree")) constructions_of(j["tree"], used);
    if (j.contains("roots")) {
      for (const json& root : j["roots"])
        constructions_of(root, used);
    }
  }
  CHECK(records == sentences.size());
  return used;
}

// ---- the coverage report ------------------------------------------------------------------

struct TextCoverage {
  long used = -1, total = -1, general = -1, general_used = -1;
  long sentences = -1, complete = -1, partial = -1, none = -1;
  std::vector<std::string> dead;  // "never used" constructions
};

TextCoverage parse_text_coverage(const std::string& out) {
  TextCoverage c;
  static const std::regex sent(
      R"(^sentences: (\d+) \((\d+) complete, (\d+) partial, (\d+) none\)$)");
  static const std::regex head(R"(^constructions: (\d+) of (\d+) used .*$)");
  static const std::regex general(R"(^  \((\d+) of (\d+) general constructions .*$)");
  static const std::regex never(R"(^  never used \((\d+)\):$)");
  bool in_cxns = false, in_dead = false;
  for (const std::string& l : lines_of(out)) {
    std::smatch m;
    if (std::regex_match(l, m, sent)) {
      c.sentences = std::stol(m[1]);
      c.complete = std::stol(m[2]);
      c.partial = std::stol(m[3]);
      c.none = std::stol(m[4]);
    } else if (std::regex_match(l, m, head)) {
      c.used = std::stol(m[1]);
      c.total = std::stol(m[2]);
      in_cxns = true;
    } else if (in_cxns && std::regex_match(l, m, general)) {
      c.general_used = std::stol(m[1]);
      c.general = std::stol(m[2]);
    } else if (in_cxns && std::regex_match(l, m, never)) {
      in_dead = true;
    } else if (in_dead && l.rfind("    ", 0) == 0) {
      c.dead.push_back(l.substr(4, l.find("  (", 4) - 4));
    } else if (in_cxns && !l.empty() && l[0] != ' ') {
      in_cxns = in_dead = false;  // the next section (schemas)
    } else if (l.empty()) {
      in_dead = false;
    }
  }
  return c;
}

// The constructions listed under "Constructions never used" in the HTML report.
std::vector<std::string> html_dead_constructions(const std::string& html) {
  std::vector<std::string> out;
  const auto h = html.find("<h3>Constructions never used: ");
  if (h == std::string::npos) return out;
  const auto begin = html.find("<ul class=dead>", h), end = html.find("</ul>", h);
  if (begin == std::string::npos || end == std::string::npos || begin > end) return out;
  static const std::regex li(R"(<li>([^ <]+)[ <])");
  const std::string list = html.substr(begin, end - begin);
  for (auto it = std::sregex_iterator(list.begin(), list.end(), li); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1]);
  return out;
}

// Nothing the page would fetch: no scripts, style sheets, images, fonts or frames from
// elsewhere, no network address at all.
void check_self_contained(const std::string& html) {
  for (const char* banned :
       {"http://", "https://", "<script", "<link", "<img", "<iframe", "@import", "url(", "src="}) {
    INFO("the HTML report holds " << banned);
    CHECK(html.find(banned) == std::string::npos);
  }
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("</html>") != std::string::npos);
}

// The row of `name` in one of the HTML's use tables: {uses, sentences}.
std::optional<std::pair<long, long>> html_use_row(const std::string& html,
                                                  const std::string& name) {
  const std::regex row("<tr><td class=(?:words|name)>" + name +
                       "</td><td class=n>(\\d+)</td><td class=n>(\\d+)</td>");
  std::smatch m;
  if (!std::regex_search(html, m, row)) return std::nullopt;
  return std::make_pair(std::stol(m[1]), std::stol(m[2]));
}

// Checks the text report against `ecg analyze` of the same sentences, and the HTML report
// against the text one.
void check_coverage(const Ran& r, const std::string& html, const std::string& table,
                    const std::vector<std::string>& sentences, const std::string& known_dead,
                    const std::string& known_used, const TempDir& dir) {
  const TextCoverage c = parse_text_coverage(r.out);
  CHECK(c.sentences == static_cast<long>(sentences.size()));
  CHECK(c.complete + c.partial + c.none == c.sentences);
  REQUIRE(c.total > 0);
  REQUIRE(c.general >= 0);
  CHECK(c.used + static_cast<long>(c.dead.size()) == c.total);
  const std::set<std::string> dead(c.dead.begin(), c.dead.end());
  CHECK(dead.size() == c.dead.size());
  CHECK(dead.count(known_dead) == 1);
  CHECK(dead.count(known_used) == 0);
  // What the analyses use is not dead; what they do not use (and no general construction
  // counts for) is: the used ones are those plus the general ones used through a subtype.
  const std::set<std::string> used = used_by_analyses(table, sentences, dir);
  CHECK(used.count(known_used) == 1);
  CHECK(used.count(known_dead) == 0);
  for (const std::string& u : used) {
    INFO(u << " is in a best analysis but reported never used");
    CHECK(dead.count(u) == 0);
  }
  CHECK(static_cast<long>(used.size()) + c.general_used == c.used);
  // The HTML report: self-contained, its chart, and the same dead grammar.
  check_self_contained(html);
  CHECK(html.find("<table class=chart>") != std::string::npos);
  CHECK(html.find("<div class=\"bar ") != std::string::npos);
  CHECK(html.find("<h2 id=dead>Dead grammar</h2>") != std::string::npos);
  const std::vector<std::string> html_dead = html_dead_constructions(html);
  CHECK(std::set<std::string>(html_dead.begin(), html_dead.end()) == dead);
  const auto row = html_use_row(html, known_used);
  REQUIRE(row.has_value());
  CHECK(row->first >= row->second);
  CHECK(row->second >= 1);
}

// The grammar's EXAMPLE_SENTENCES block of a prefs file.
std::vector<std::string> example_sentences(const fs::path& prefs) {
  std::vector<std::string> out;
  bool in = false;
  for (const std::string& raw : lines_of(slurp(prefs))) {
    const std::string l = trim(raw);
    if (!in) {
      in = l.rfind("EXAMPLE_SENTENCES", 0) == 0;
      continue;
    }
    if (l == ";") break;
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

}  // namespace

TEST_CASE("ecg eval: the English and Spanish corpora pass end to end and are stored",
          "[eval][store]") {
  TempDir dir("corpora");
  const std::string db = dir / "eval.sqlite";
  struct Corpus {
    const char* folder;
    std::vector<std::string> options;
    const char* table;
  };
  long en_run = -1;
  for (const Corpus& c : {Corpus{"corpora/en-robot", {}, "en-robot.ecgt"},
                          Corpus{"corpora/es-robot", {"--lang", "es"}, "es-robot.ecgt"}}) {
    INFO(c.folder);
    const CorpusCounts want = count_corpus(source(c.folder));
    REQUIRE(want.items > 100);
    std::vector<std::string> args = {"eval", source(c.folder).string(), "--db", db};
    args.insert(args.end(), c.options.begin(), c.options.end());
    const Ran r = ecg(args, dir);
    INFO(r.both());
    CHECK(r.status == 0);
    const auto totals = summary(r.out);
    REQUIRE(totals.has_value());
    CHECK(totals->passed == want.items - want.skipped - want.xfail);
    CHECK(totals->failed == 0);
    CHECK(fail_lines(r.out).empty());
    const auto line = run_line(r.out);
    REQUIRE(line.has_value());
    CHECK(line->items == want.items);
    CHECK(line->per_second > 0);
    WARN(c.folder << ": " << line->items << " items in " << line->seconds << " s ("
                  << line->per_second << " items/s); us/turn: analysis "
                  << stage_table(r.out)["analysis"].us_per_turn << ", n-tuple "
                  << stage_table(r.out)["ntuple"].us_per_turn << ", solver "
                  << stage_table(r.out)["solver"].us_per_turn);
    check_stored_run(db, line->run, want, c.table, source(c.folder), r.out);
    if (en_run < 0) en_run = line->run;
  }
  // Both runs are in the one file, listed as complete.
  const Ran list = ecg({"compare", "--list", "--db", db}, dir);
  INFO(list.both());
  CHECK(list.status == 0);
  CHECK(lines_of(list.out).size() == 3);  // the header and the two runs
  CHECK(list.out.find("incomplete") == std::string::npos);

  // --world-for needed stops the items with no solver or world expectation at the n-tuple:
  // the same verdicts and n-tuples as the full run (a discourse reused across items once
  // read past the end of its mention stack here: failures, or a crash).
  const CorpusCounts want = count_corpus(source("corpora/en-robot"));
  const Ran needed =
      ecg({"eval", source("corpora/en-robot").string(), "--db", db, "--world-for", "needed"}, dir);
  INFO(needed.both());
  CHECK(needed.status == 0);
  const auto totals = summary(needed.out);
  REQUIRE(totals.has_value());
  CHECK(totals->passed == want.items - want.skipped - want.xfail);
  CHECK(totals->failed == 0);
  const auto line = run_line(needed.out);
  REQUIRE(line.has_value());
  const Ran cmp = ecg({"compare", S(en_run), S(line->run), "--db", db}, dir);
  INFO(cmp.both());
  CHECK(cmp.status == 0);
  CHECK(compare_section(cmp.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK(compare_section(cmp.out, "failed in A, pass in B") == std::set<std::string>{});
  CHECK(compare_section(cmp.out, "number of analyses changed") == std::set<std::string>{});
  Sql q(db);
  REQUIRE(q.ok());
  CHECK(q.integer("SELECT COUNT(*) FROM results a JOIN results b ON a.item_id = b.item_id AND "
                  "a.turn = b.turn AND a.stage = b.stage WHERE a.run_id = " +
                  S(en_run) + " AND b.run_id = " + S(line->run) + " AND a.stage = 'ntuple'") ==
        want.turns);
  CHECK(q.integer("SELECT COUNT(*) FROM results a JOIN results b ON a.item_id = b.item_id AND "
                  "a.turn = b.turn AND a.stage = b.stage WHERE a.run_id = " +
                  S(en_run) + " AND b.run_id = " + S(line->run) +
                  " AND a.stage = 'ntuple' AND a.ntuple IS NOT b.ntuple") == 0);
  // Fewer solver rows: only the items that need the world ran it.
  CHECK(q.integer("SELECT COUNT(*) FROM results WHERE run_id = " + S(line->run) +
                  " AND stage = 'solver'") < want.turns);
}

TEST_CASE("ecg compare: a grammar without one construction breaks exactly its items",
          "[eval][compare]") {
  TempDir dir("broken");
  // The layout en-robot.prefs expects: grammars/en-robot/, grammars/robot.templates
  // (TEMPLATE_PATH = ../robot.templates), tokens/en-robot.tokens (../../tokens/...).
  const fs::path grammars = dir.path / "grammars";
  fs::create_directories(grammars);
  fs::create_directories(dir.path / "tokens");
  fs::copy(source("grammars/en-robot"), grammars / "en-robot", fs::copy_options::recursive);
  fs::copy_file(source("grammars/robot.templates"), grammars / "robot.templates");
  fs::copy_file(source("tokens/en-robot.tokens"), dir.path / "tokens/en-robot.tokens");
  // Remove BetweenPhrase ("between the red box and the blue box"): its header line and its
  // indented body.
  const fs::path grm = grammars / "en-robot/general/prepositions.grm";
  std::string kept;
  bool removing = false, removed = false;
  for (const std::string& l : lines_of(slurp(grm))) {
    if (l.rfind("construction BetweenPhrase", 0) == 0) {
      removing = removed = true;
      continue;
    }
    if (removing && !l.empty() && l[0] != ' ' && l[0] != '\t') removing = false;
    if (!removing) kept += l + "\n";
  }
  REQUIRE(removed);
  write_file(grm, kept);
  const std::string broken = dir / "broken.ecgt";
  const Ran built =
      run(binary("ecgc"), {"build", (grammars / "en-robot/en-robot.prefs").string(), "-o", broken},
          dir);
  INFO(built.both());
  REQUIRE(built.status == 0);
  REQUIRE(fs::exists(broken));

  const std::string db = dir / "eval.sqlite", corpus = source("corpora/en-robot").string();
  const Ran a = ecg({"eval", corpus, "--db", db}, dir);
  INFO(a.both());
  REQUIRE(a.status == 0);
  const Ran b = ecg({"eval", corpus, "-t", broken, "--db", db}, dir);
  INFO(b.both());
  CHECK(b.status == 1);  // some item fails
  const auto run_a = run_line(a.out), run_b = run_line(b.out);
  REQUIRE(run_a.has_value());
  REQUIRE(run_b.has_value());
  const auto totals = summary(b.out);
  REQUIRE(totals.has_value());
  const std::set<std::string> failed = fail_lines(b.out);
  CHECK(static_cast<long>(failed.size()) == totals->failed);
  CHECK_FALSE(failed.empty());
  CHECK(failed.size() < 10);  // a handful of items, not the whole corpus
  // Every item that broke says "between"; every item that says "between" broke.
  Sql q(db);
  REQUIRE(q.ok());
  const auto broke_in_db = q.rows(
      "SELECT a.input FROM run_items a JOIN run_items b ON a.item_id = b.item_id WHERE "
      "a.run_id = " +
      S(run_a->run) + " AND b.run_id = " + S(run_b->run) +
      " AND a.verdict = 'pass' AND b.verdict = 'fail'");
  CHECK(broke_in_db.size() == failed.size());
  for (const auto& row : broke_in_db) {
    INFO(row[0]);
    CHECK(row[0].find("between") != std::string::npos);
  }
  CHECK(q.integer("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(run_a->run) +
                  " AND input LIKE '%between%'") == static_cast<long>(failed.size()));

  const Ran cmp = ecg({"compare", S(run_a->run), S(run_b->run), "--db", db}, dir);
  INFO(cmp.both());
  CHECK(cmp.status == 1);  // something broke
  CHECK(compare_section(cmp.out, "passed in A, fail in B") == failed);
  CHECK(compare_section(cmp.out, "failed in A, pass in B") == std::set<std::string>{});
  // The other way round, they are the fixed ones.
  const Ran back = ecg({"compare", "last", "last~1", "--db", db}, dir);
  INFO(back.both());
  CHECK(back.status == 0);
  CHECK(compare_section(back.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK(compare_section(back.out, "failed in A, pass in B") == failed);
  CHECK(ecg({"compare", "1", "99", "--db", db}, dir).status == 2);
}

TEST_CASE("ecg eval: a run killed with SIGKILL keeps whole items and --resume finishes it",
          "[eval][store]") {
  TempDir dir("kill");
  const std::string db = dir / "eval.sqlite", corpus = source("corpora/en-robot").string();
  const CorpusCounts want = count_corpus(corpus);
  // The uninterrupted run, to compare with.
  const Ran whole = ecg({"eval", corpus, "--db", db}, dir);
  INFO(whole.both());
  REQUIRE(whole.status == 0);
  const auto whole_totals = summary(whole.out);
  const auto whole_run = run_line(whole.out);
  REQUIRE(whole_totals.has_value());
  REQUIRE(whole_run.has_value());

  // One worker, so that the run lasts long enough to be caught midway.
  const std::string exe = binary("ecg").string(), out = dir / "killed.out";
  std::vector<std::string> args = {exe, "eval", corpus, "--db", db, "-j", "1"};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, exe.c_str(), &files, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&files);
  const long killed_run = whole_run->run + 1;
  const long threshold = want.items / 4;
  long seen = 0;
  bool exited = false;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    Sql poll(db);
    auto n = !poll.ok()
                 ? std::nullopt
                 : poll.try_rows("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(killed_run));
    if (n && !n->empty()) seen = std::stol((*n)[0][0]);
    if (seen >= threshold) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  INFO("items stored when killed: " << seen);
  REQUIRE_FALSE(exited);  // the run finished before it could be killed
  REQUIRE(seen >= threshold);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);

  {
    Sql q(db);
    REQUIRE(q.ok());
    CHECK(q.text("PRAGMA integrity_check") == "ok");
    CHECK(q.rows("PRAGMA foreign_key_check").empty());
    const auto info = q.rows("SELECT complete, finished FROM runs WHERE id = " + S(killed_run));
    REQUIRE(info.size() == 1);
    CHECK(info[0][0] == "0");
    CHECK(info[0][1] == "NULL");
    const long stored = q.integer("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(killed_run));
    CHECK(stored >= threshold);
    CHECK(stored < want.items);
    // Items are stored in corpus order, each whole: the same verdict and the same result
    // rows as in the uninterrupted run; no result without its item.
    CHECK(q.integer("SELECT MAX(ordinal) FROM run_items WHERE run_id = " + S(killed_run)) ==
          stored - 1);
    CHECK(q.integer("SELECT COUNT(*) FROM results r WHERE NOT EXISTS (SELECT 1 FROM run_items i "
                    "WHERE i.run_id = r.run_id AND i.item_id = r.item_id)") == 0);
    const std::string same =
        "SELECT COUNT(*) FROM run_items k JOIN run_items w ON w.item_id = k.item_id AND "
        "w.run_id = " +
        S(whole_run->run) + " WHERE k.run_id = " + S(killed_run);
    CHECK(q.integer(same) == stored);
    CHECK(q.integer(same + " AND k.verdict = w.verdict AND (SELECT COUNT(*) FROM results x WHERE "
                           "x.run_id = k.run_id AND x.item_id = k.item_id) = (SELECT COUNT(*) FROM "
                           "results y WHERE y.run_id = w.run_id AND y.item_id = w.item_id) AND "
                           "(SELECT TOTAL(checks) FROM results x WHERE x.run_id = k.run_id AND "
                           "x.item_id = k.item_id) = (SELECT TOTAL(checks) FROM results y WHERE "
                           "y.run_id = w.run_id AND y.item_id = w.item_id)") == stored);
    const Ran list = ecg({"compare", "--list", "--db", db}, dir);
    CHECK(list.out.find("incomplete") != std::string::npos);
    seen = stored;
  }

  const Ran resumed = ecg({"eval", "--resume", S(killed_run), "--db", db}, dir);
  INFO(resumed.both());
  CHECK(resumed.status == 0);
  const auto totals = summary(resumed.out);
  const auto line = run_line(resumed.out);
  REQUIRE(totals.has_value());
  REQUIRE(line.has_value());
  CHECK(line->run == killed_run);
  CHECK(line->items == want.items - seen);  // only what was missing
  CHECK(totals->passed == whole_totals->passed);
  CHECK(totals->failed == whole_totals->failed);
  Sql q(db);
  REQUIRE(q.ok());
  CHECK(q.text("SELECT complete FROM runs WHERE id = " + S(killed_run)) == "1");
  CHECK(q.integer("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(killed_run)) == want.items);
  CHECK(q.integer("SELECT COUNT(DISTINCT ordinal) FROM run_items WHERE run_id = " +
                  S(killed_run)) == want.items);
  CHECK(q.integer("SELECT COUNT(*) FROM results WHERE run_id = " + S(killed_run)) ==
        q.integer("SELECT COUNT(*) FROM results WHERE run_id = " + S(whole_run->run)));
  const Ran cmp = ecg({"compare", S(whole_run->run), S(killed_run), "--db", db}, dir);
  INFO(cmp.both());
  CHECK(cmp.status == 0);
  CHECK(compare_section(cmp.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK(compare_section(cmp.out, "failed in A, pass in B") == std::set<std::string>{});
  CHECK(cmp.out.find("only in") == std::string::npos);
  // A run that is not there cannot be resumed.
  const Ran missing = ecg({"eval", "--resume", "99", "--db", db}, dir);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("no run 99") != std::string::npos);
}

TEST_CASE("ecg eval --update rewrites a wrong expectation from what the system does",
          "[eval][update]") {
  TempDir dir("update");
  const std::string original = slurp(source("corpora/en-robot/seed.corpus"));
  const std::string corpus = dir / "seed.corpus", db = dir / "eval.sqlite";
  const std::string right = "ntuple: /process/goal/x = 1.0",
                    wrong = "ntuple: /process/goal/x = 5.0";
  const auto at = original.find(right + "\n");
  REQUIRE(at != std::string::npos);
  const long line =
      std::count(original.begin(), original.begin() + static_cast<long>(at), '\n') + 1;
  std::string edited = original;
  edited.replace(at, right.size(), wrong);
  const CorpusCounts want = count_corpus(source("corpora/en-robot/seed.corpus"));
  REQUIRE(want.items >= 5);

  auto expect_one_failure = [&](const std::string& why) {
    INFO(why);
    const Ran r = ecg({"eval", corpus, "--db", db}, dir);
    INFO(r.both());
    CHECK(r.status == 1);
    const auto totals = summary(r.out);
    REQUIRE(totals.has_value());
    CHECK(totals->failed == 1);
    CHECK(totals->passed == want.items - 1);
    const std::set<std::string> failed = fail_lines(r.out);
    REQUIRE(failed.size() == 1);
    CHECK(failed.begin()->find(": move-location") != std::string::npos);
    CHECK(r.out.find("seed.corpus:" + S(line) + ": 'Robot1, move to location 1 2!': expected " +
                     wrong + "; it is 1.0\n") != std::string::npos);
  };
  write_file(corpus, edited);
  expect_one_failure("the edited corpus");

  // --stages solver leaves the n-tuple lines alone: the wrong one stays.
  const Ran solver_only = ecg({"eval", corpus, "--db", db, "--update", "--stages", "solver"}, dir);
  INFO(solver_only.both());
  CHECK(solver_only.status == 0);
  CHECK(slurp(corpus) == edited);
  expect_one_failure("after --update --stages solver");

  // --update: the file is rewritten, here back to what it was (the seed corpus is itself a
  // snapshot), and the item passes.
  const Ran updated = ecg({"eval", corpus, "--db", db, "--update"}, dir);
  INFO(updated.both());
  CHECK(updated.status == 0);
  CHECK(updated.out.find("updated " + S(want.items) + " items in 1 files") != std::string::npos);
  const std::string now = slurp(corpus);
  CHECK(now.find(wrong) == std::string::npos);
  CHECK(now.find(right + "\n") != std::string::npos);
  CHECK(now == original);
  CHECK_FALSE(fs::exists(corpus + ".update"));
  const Ran again = ecg({"eval", corpus, "--db", db}, dir);
  INFO(again.both());
  CHECK(again.status == 0);
  const auto totals = summary(again.out);
  REQUIRE(totals.has_value());
  CHECK(totals->passed == want.items);
  CHECK(totals->failed == 0);
  // Snapshots are of fresh runs only.
  CHECK(ecg({"eval", "--resume", "1", "--update", "--db", db}, dir).status == 2);
}

TEST_CASE("ecg coverage: the compRobots grammar with its example sentences", "[coverage]") {
  const fs::path prefs = fs::path(CONSTRUE_SHARED_DIR) / "ecg-grammars/compRobots.prefs";
  if (!fs::exists(prefs)) {
    WARN("skipped: " << prefs.string()
                     << " is absent (../shared/ecg-grammars; set CONSTRUE_SHARED_DIR)");
    return;
  }
  TempDir dir("cov_icsi");
  const std::string table = dir / "compRobots.ecgt", html = dir / "coverage.html";
  const Ran built = run(binary("ecgc"), {"build", prefs.string(), "-o", table, "-w"}, dir);
  INFO(built.both());
  REQUIRE(built.status == 0);
  const std::vector<std::string> sentences = example_sentences(prefs);
  REQUIRE(sentences.size() >= 10);
  const Ran r = ecg({"coverage", "-t", table, "--examples", "--html", html}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  CHECK(r.out.find("HTML report: " + html) != std::string::npos);
  // No example says "himself"; every addressed command ("robot1, ...") is an
  // AddressedImperative.
  for (const std::string& s : sentences)
    REQUIRE(s.find("himself") == std::string::npos);
  check_coverage(r, slurp(html), table, sentences, "Himself", "AddressedImperative", dir);
  // Without sentences there is nothing to measure.
  CHECK(ecg({"coverage", "-t", table}, dir).status == 2);
}

TEST_CASE("ecg coverage: the English robot grammar with its corpus", "[coverage]") {
  TempDir dir("cov_en");
  const std::string html = dir / "coverage.html";
  const fs::path corpus = source("corpora/en-robot");
  const Ran r = ecg({"coverage", corpus.string(), "--html", html}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  const CorpusCounts want = count_corpus(corpus);
  const std::string page = slurp(html);
  // UnknownWord is the fallback for words the lexicon lacks: no analysis here needs it.
  // BetweenPhrase covers the three "between" items.
  check_coverage(r, page, (fs::path(CONSTRUE_BINARY_DIR) / "share/en-robot.ecgt").string(),
                 want.utterances, "UnknownWord", "BetweenPhrase", dir);
  const TextCoverage c = parse_text_coverage(r.out);
  // A general construction counts each sentence that uses something below it once: every
  // sentence with an analysis has a word in it.
  const auto word = html_use_row(page, "Word");
  REQUIRE(word.has_value());
  CHECK(word->second == c.complete + c.partial);
  // Schemas roll up the same way: Process is used through Motion and the others.
  CHECK(r.out.find("\n    Process\n") == std::string::npos);
  const auto process = html_use_row(page, "Process"), motion = html_use_row(page, "Motion");
  REQUIRE(process.has_value());
  REQUIRE(motion.has_value());
  CHECK(process->first > motion->first);
  CHECK(process->second >= motion->second);
  // The sentences that are not covered come first in the page, each with why.
  const auto uncovered = page.find("<h2 id=uncovered>"), dead = page.find("<h2 id=dead>");
  REQUIRE(uncovered != std::string::npos);
  REQUIRE(dead != std::string::npos);
  CHECK(uncovered < dead);
  CHECK(page.find("Sentences not covered completely: " + S(c.partial + c.none) + "</h2>") !=
        std::string::npos);
  CHECK(page.find("box the push!") < dead);
}

TEST_CASE("ecg coverage: the HTML report renders in headless Chromium", "[coverage][html]") {
  const fs::path chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) {
    WARN("chromium not installed: skipped");
    return;
  }
  TempDir dir("cov_png");
  const std::string html = dir / "coverage.html", png = dir / "coverage.png";
  const Ran r = ecg({"coverage", source("corpora/en-robot").string(), "--html", html}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  const Ran shot = run("/usr/bin/timeout",
                       {"120", chromium.string(), "--headless", "--no-sandbox", "--disable-gpu",
                        "--user-data-dir=" + (dir / "profile"), "--screenshot=" + png,
                        "--window-size=1200,1600", "file://" + html},
                       dir);
  INFO(shot.both());
  CHECK(shot.status == 0);
  REQUIRE(fs::exists(png));
  const std::string bytes = slurp(png);
  REQUIRE(bytes.size() > 24);
  CHECK(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width and height, big-endian, at bytes 16..23.
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  CHECK(bytes.substr(12, 4) == "IHDR");
  CHECK(be32(16) == 1200);
  CHECK(be32(20) == 1600);
  CHECK(bytes.size() > 50 * 1024);  // a page of text, tables and bars, not a blank one
}
