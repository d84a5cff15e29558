// The ecgc binary as a process (build/bin/ecgc, from CONSTRUE_BINARY_DIR): exit statuses,
// the text format (`path:line:col: error|warning: message [id]`, the line, a caret), JSON
// output, sorting, and recovery after a syntax error.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "test_ecgc_lint_support.hpp"

using namespace lint_test;

namespace {

const fs::path kFiles = kLintDir / "files";
const std::regex kHeader(R"(^(.+):(\d+):(\d+): (error|warning): (.+) \[([a-z0-9-]+)\]$)");

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    out.push_back(line);
  return out;
}

// Three independent syntax errors in three definitions, and a good one between them: the
// parser recovers at each next definition.
const char* kThreeErrors =
    "package lint\n"
    "schema Thing\n"
    "  roles\n"
    "    category\n"
    "    owner\n"
    "  constraints\n"
    "    category owner\n"  // no operator
    "schema Good\n"
    "  roles\n"
    "    x\n"
    "schema Place\n"
    "  roles\n"
    "    region\n"
    "  constraints\n"
    "    region <-- 3\n"  // a number
    "schema Item\n"
    "  roles\n"
    "    size\n"
    "  constraints\n"
    "    size # big\n";  // '#' takes an @type or a string

}  // namespace

TEST_CASE("cli: exit status 0 without errors, 1 with errors, 2 for unusable arguments",
          "[lint][cli]") {
  files_test::TempDir tmp;
  REQUIRE(fs::exists(ecgc_binary()));
  CHECK(run_ecgc({"lint", (kLintDir / "projects/base/project.prefs").string()}, tmp).status == 0);
  // Warnings only: still 0.
  Run warned = run_ecgc({"check-file", (kFiles / "nested-comment.grm").string()}, tmp);
  CHECK(warned.status == 0);
  CHECK(warned.err.find(": warning: ") != std::string::npos);
  CHECK(run_ecgc({"check-file", (kFiles / "unknown-role.grm").string()}, tmp).status == 1);
  CHECK(
      run_ecgc({"lint", (kLintDir / "projects/missing-root/project.prefs").string()}, tmp).status ==
      1);
  // -Werror turns the warning into an error.
  CHECK(
      run_ecgc({"check-file", "--Werror", (kFiles / "nested-comment.grm").string()}, tmp).status ==
      1);

  CHECK(run_ecgc({}, tmp).status == 2);
  CHECK(run_ecgc({"frobnicate"}, tmp).status == 2);
  CHECK(run_ecgc({"lint"}, tmp).status == 2);
  CHECK(run_ecgc({"lint", "--no-such-option", "x.prefs"}, tmp).status == 2);
  Run missing = run_ecgc({"lint", (tmp.path() / "absent.prefs").string()}, tmp);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("cannot read") != std::string::npos);
  CHECK(run_ecgc({"check-file", tmp.path().string()}, tmp).status == 2);  // a folder
  CHECK(run_ecgc({"stats", (tmp.path() / "absent.prefs").string()}, tmp).status == 2);
  CHECK(run_ecgc({"lint", "--help"}, tmp).status == 0);
}

TEST_CASE("cli: a disabled check never changes what is built", "[lint][cli]") {
  files_test::TempDir tmp;
  const std::string missing_root = (kLintDir / "projects/missing-root/project.prefs").string();
  const fs::path table = tmp.path() / "out.ecgt";
  // An error's id cannot be disabled: refused as a usage error, nothing written.
  Run refused =
      run_ecgc({"build", missing_root, "-o", table.string(), "--disable", "missing-root"}, tmp);
  CHECK(refused.status == 2);
  CHECK(refused.err.find("'missing-root' is an error and cannot be disabled") != std::string::npos);
  CHECK_FALSE(fs::exists(table));
  CHECK(run_ecgc({"lint", missing_root, "--disable", "missing-root"}, tmp).status == 2);
  // With the error: exit 1, no table, and an existing table is left as it was.
  { std::ofstream(table) << "previous"; }
  CHECK(run_ecgc({"build", missing_root, "-o", table.string()}, tmp).status == 1);
  CHECK(slurp(table) == "previous");
  // A warning's id can be disabled; the table is the same with and without it.
  const std::string nested = (kLintDir / "projects/inflection-stray-comma/project.prefs").string();
  const fs::path a = tmp.path() / "a.ecgt", b = tmp.path() / "b.ecgt";
  CHECK(run_ecgc({"build", nested, "-o", a.string()}, tmp).status == 0);
  Run quiet =
      run_ecgc({"build", nested, "-o", b.string(), "--disable", "inflection-stray-comma"}, tmp);
  CHECK(quiet.status == 0);
  CHECK(quiet.err.find("inflection-stray-comma") == std::string::npos);
  CHECK(fs::file_size(a) > 0);
  CHECK(slurp(a) == slurp(b));
  // --strict makes it an error again, whatever -w or --disable say: no table.
  const fs::path c = tmp.path() / "c.ecgt";
  Run strict = run_ecgc(
      {"build", nested, "-o", c.string(), "--strict", "-w", "--disable", "inflection-stray-comma"},
      tmp);
  CHECK(strict.status == 1);
  CHECK(strict.err.find("error: ") != std::string::npos);
  CHECK_FALSE(fs::exists(c));
  // No temporary file is left behind in the target's folder.
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  }
}

TEST_CASE("cli: text diagnostics with the line and a caret, sorted by file and line",
          "[lint][cli]") {
  files_test::TempDir tmp;
  std::string grm = tmp.write("three.grm", kThreeErrors);
  Run r = run_ecgc({"check-file", grm}, tmp);
  CHECK(r.status == 1);
  CHECK(r.out.empty());  // diagnostics go to stderr
  std::vector<std::string> lines = lines_of(r.err);
  std::vector<std::pair<std::string, int>> where;
  std::vector<std::string> checks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, kHeader)) continue;
    where.emplace_back(m[1].str(), std::stoi(m[2].str()));
    checks.push_back(m[6].str());
    CHECK(m[1].str() == grm);
    // The offending line, indented by two, then a caret under the column.
    REQUIRE(i + 2 < lines.size());
    std::string source = lines_of(kThreeErrors)[static_cast<std::size_t>(std::stoi(m[2])) - 1];
    CHECK(lines[i + 1] == "  " + source);
    std::size_t column = std::stoul(m[3].str());
    CHECK(lines[i + 2].find('^') == column + 1);
  }
  // Three independent errors, each reported: the parser does not stop at the first.
  CHECK(checks == Strings{"missing-token", "bad-number", "unexpected-token"});
  CHECK(std::is_sorted(where.begin(), where.end()));
  CHECK(lines.back() == "3 error(s), 0 warning(s)");
}

TEST_CASE("cli: --format=json gives parseable objects with every field", "[lint][cli]") {
  files_test::TempDir tmp;
  std::string grm = tmp.write("three.grm", kThreeErrors);
  Run r = run_ecgc({"check-file", "--format=json", grm}, tmp);
  CHECK(r.status == 1);
  nlohmann::json all = nlohmann::json::parse(r.out);  // throws (and fails) if malformed
  REQUIRE(all.is_array());
  REQUIRE(all.size() == 3);
  std::vector<int> lines;
  for (const auto& d : all) {
    for (const char* key : {"file", "line", "column", "severity", "check", "message"}) {
      INFO(key);
      CHECK(d.contains(key));
    }
    CHECK(d["file"] == grm);
    CHECK(d["severity"] == "error");
    CHECK(d["column"].get<int>() >= 1);
    lines.push_back(d["line"].get<int>());
  }
  CHECK(lines == std::vector<int>{7, 15, 20});
  CHECK(all[0]["check"] == "missing-token");

  // A project: several files, sorted by file then line.
  Run p = run_ecgc({"lint", "--format=json",
                    (kLintDir / "projects/file-without-package/project.prefs").string()},
                   tmp);
  CHECK(p.status == 0);
  nlohmann::json pj = nlohmann::json::parse(p.out);
  REQUIRE(pj.size() == 1);
  CHECK(pj[0]["check"] == "file-without-package");
  CHECK(pj[0]["severity"] == "warning");
  CHECK(std::string(pj[0]["file"]).ends_with("grammar/b.grm"));
}

TEST_CASE("cli: garbage files give diagnostics and a clean exit", "[lint][cli][garbage]") {
  files_test::TempDir tmp;
  std::string bytes;
  for (int i = 0; i < 20000; ++i)
    bytes += static_cast<char>((i * 7919) & 0xff);
  Run binary = run_ecgc({"check-file", tmp.write("binary.grm", bytes)}, tmp);
  CHECK(binary.status == 1);
  CHECK(binary.err.find(" error: ") != std::string::npos);
  Run json = run_ecgc({"check-file", "--format=json", tmp.write("binary.grm", bytes)}, tmp);
  CHECK(json.status == 1);
  CHECK(nlohmann::json::parse(json.out).size() > 0);  // still valid JSON
  Run empty = run_ecgc({"check-file", tmp.write("empty.grm", "")}, tmp);
  CHECK(empty.status == 0);
  CHECK(empty.err.empty());
}
