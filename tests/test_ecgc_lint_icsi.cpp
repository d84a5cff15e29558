// ecgc lint on the public ICSI grammars in ../shared/ecg-grammars (skipped when absent):
// compRobots and core lint without an error and with exactly the reviewed warnings of
// tests/lint/icsi/*.expected; research, broken upstream, is reported precisely; the counts
// of `ecgc stats`; and the time lint takes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <ctime>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "test_ecgc_lint_support.hpp"

using namespace lint_test;

namespace {

const fs::path kGrammars = files_test::shared_grammars();

struct Linted {
  Strings summary;
  std::size_t errors = 0;
  double cpu_ms = 0;
};

Linted lint(const std::string& prefs) {
  std::clock_t t0 = std::clock();
  ecgc::Diagnostics diags;
  std::optional<ecgc::Project> project = ecgc::load_project((kGrammars / prefs).string(), diags);
  REQUIRE(project);
  ecgc::Grammar g = ecgc::resolve(*project, diags);
  Linted out;
  out.cpu_ms = 1000.0 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  out.errors = diags.error_count();
  out.summary = summary(diags, project->sources, kGrammars);
  return out;
}

bool skip_without_grammars() {
  if (files_test::have_shared_grammars()) return false;
  WARN("SKIPPED: the ICSI grammars are not in " << kGrammars.string() << " (CONSTRUE_SHARED_DIR)");
  return true;
}

// The number printed after `label` at the start of a line of `ecgc stats`.
std::string stat(const std::string& out, const std::string& label) {
  std::smatch m;
  std::regex re("(^|\n)" + label + " +([^\n]*)");
  return std::regex_search(out, m, re) ? m[2].str() : std::string("(missing)");
}

}  // namespace

TEST_CASE("icsi: compRobots lints without error, with exactly the reviewed warnings",
          "[lint][icsi]") {
  if (skip_without_grammars()) return;
  Linted r = lint("compRobots.prefs");
  CHECK(r.errors == 0);
  CHECK(r.summary == read_expected(kLintDir / "icsi/compRobots.expected"));
}

TEST_CASE("icsi: core lints without error, with exactly the reviewed warnings", "[lint][icsi]") {
  if (skip_without_grammars()) return;
  Linted r = lint("core.prefs");
  CHECK(r.errors == 0);
  CHECK(r.summary == read_expected(kLintDir / "icsi/core.expected"));
}

TEST_CASE("icsi: research names the missing packages where the prefs file names them",
          "[lint][icsi]") {
  if (skip_without_grammars()) return;
  Linted r = lint("research.prefs");
  CHECK(r.errors > 0);
  CHECK(r.summary == read_expected(kLintDir / "icsi/research.expected"));
  // The essentials, spelled out: the three packages at their PACKAGE_NAME lines, the missing
  // ROOT, and the rest of the grammar still checked (errors in research's own files).
  for (const char* line : {"unknown-package research.prefs:10", "unknown-package research.prefs:11",
                           "unknown-package research.prefs:12", "missing-root research.prefs:9"}) {
    INFO(line);
    CHECK(std::count(r.summary.begin(), r.summary.end(), line) == 1);
  }
  CHECK(std::any_of(r.summary.begin(), r.summary.end(), [](const std::string& s) {
    return s.find(" research/schemas/") != std::string::npos;
  }));
}

TEST_CASE("icsi: ecgc lint and stats through the binary", "[lint][icsi][cli]") {
  if (skip_without_grammars()) return;
  files_test::TempDir tmp;
  Run lint_run = run_ecgc({"lint", (kGrammars / "compRobots.prefs").string()}, tmp);
  CHECK(lint_run.status == 0);
  CHECK(lint_run.err.find(" error: ") == std::string::npos);
  CHECK(run_ecgc({"lint", (kGrammars / "core.prefs").string()}, tmp).status == 0);
  Run research = run_ecgc({"lint", (kGrammars / "research.prefs").string()}, tmp);
  CHECK(research.status == 1);
  CHECK(research.err.find("package 'motion' named in PACKAGE_NAME is not defined") !=
        std::string::npos);
  // Text diagnostics of several files, sorted by file and then line.
  std::vector<std::pair<std::string, int>> where;
  std::istringstream lines(research.err);
  std::regex header(R"(^(.+):(\d+):(\d+): (error|warning): .* \[[a-z0-9-]+\]$)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, header)) where.emplace_back(m[1].str(), std::stoi(m[2].str()));
  }
  CHECK(where.size() == read_expected(kLintDir / "icsi/research.expected").size());
  CHECK(std::is_sorted(where.begin(), where.end()));

  Run stats = run_ecgc({"stats", (kGrammars / "compRobots.prefs").string()}, tmp);
  CHECK(stats.status == 0);
  // The ICSI analyzer counts 384 constructions, 166 schemas and 460 ontology types: the 452
  // declared in the three .ont files plus the 8 built-in types.
  CHECK(stat(stats.out, "constructions").starts_with("384 "));
  CHECK(stat(stats.out, "schemas") == "166");
  CHECK(stat(stats.out, "ontology types") == "452 (+8 built-in)");
  CHECK(stats.out.find("time: load+parse ") != std::string::npos);
}

TEST_CASE("icsi: linting compRobots takes well under a second", "[lint][icsi][speed]") {
  if (skip_without_grammars()) return;
  Linted r = lint("compRobots.prefs");
  // Processor time, not wall time, so that a busy machine does not fail the test. The figure
  // is a few hundred milliseconds in a Release build; sanitizers make it many times slower.
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
  WARN("lint compRobots.prefs: " << r.cpu_ms << " ms of processor time (no bound checked)");
#else
  INFO("lint compRobots.prefs: " << r.cpu_ms << " ms of processor time");
  CHECK(r.cpu_ms < 1000);
#endif
}

namespace {

// The undefined names the ICSI analyzer reports for a grammar it refuses, from
// reference/icsi-more-verdicts.txt: "... undefined type constraint: X" and "Parent type X of
// type Y is undefined.".
std::map<std::string, std::set<std::string>> icsi_refusal_causes() {
  std::ifstream in(kGrammars / "reference/icsi-more-verdicts.txt");
  std::map<std::string, std::set<std::string>> out;
  std::string prefs;
  const std::regex role(R"(undefined type constraint: (\S+))");
  const std::regex parent(R"(Parent type (\S+) of type \S+ is undefined)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line.rfind("=== ", 0) == 0 && line.ends_with(".prefs")) {
      prefs = line.substr(4);
    } else if (line.rfind("verdict: refused", 0) == 0) {
      out[prefs];
    } else if (line.rfind("error: ", 0) == 0 &&
               (std::regex_search(line, m, role) || std::regex_search(line, m, parent))) {
      out[prefs].insert(m[1].str());
    }
  }
  return out;
}

}  // namespace

TEST_CASE("icsi: every prefs file gets the ICSI analyzer's verdict from ecgc lint",
          "[lint][icsi][cli]") {
  if (skip_without_grammars()) return;
  files_test::TempDir tmp;
  // Loaded by the ICSI analyzer: exit 0, warnings only.
  for (const char* prefs : {"compRobots.prefs", "core.prefs", "base_old.prefs"}) {
    INFO(prefs);
    Run r = run_ecgc({"lint", (kGrammars / prefs).string()}, tmp);
    CHECK(r.status == 0);
    CHECK(r.err.find(" error: ") == std::string::npos);
  }
  // Refused: exit 1, and every type the ICSI analyzer names as undefined is named as such.
  const auto causes = icsi_refusal_causes();
  REQUIRE(causes.size() == 3);  // starcraft, winograd, research_speech
  for (const auto& [prefs, names] : causes) {
    INFO(prefs);
    Run r = run_ecgc({"lint", (kGrammars / prefs).string()}, tmp);
    CHECK(r.status == 1);
    CHECK(!names.empty());
    for (const std::string& name : names) {
      INFO(name);
      std::regex named("error: (role type|parent) '" + name +
                       "' .*is not a defined (schema|construction)");
      CHECK(std::regex_search(r.err, named));
    }
  }
  // research.prefs: ICSI's "Grammar missing a root construction", with why ROOT is not
  // reachable, and the PACKAGE_NAME entries no file defines still named.
  Run research = run_ecgc({"lint", (kGrammars / "research.prefs").string()}, tmp);
  CHECK(research.status == 1);
  CHECK(research.err.find("ROOT is in package 'root', which no PACKAGE_NAME entry names and "
                          "whose importers ('base') are not selected either") != std::string::npos);
  CHECK(research.err.find("Grammar missing a root construction") != std::string::npos);
  for (const char* p : {"motion", "universal-schemas", "universal-constructions"}) {
    CHECK(research.err.find("package '" + std::string(p) + "' named in PACKAGE_NAME") !=
          std::string::npos);
  }
}

TEST_CASE("icsi: --strict refuses what the ICSI reader tolerates in base_old",
          "[lint][icsi][cli]") {
  if (skip_without_grammars()) return;
  files_test::TempDir tmp;
  Run r = run_ecgc({"lint", "--strict", (kGrammars / "base_old.prefs").string()}, tmp);
  CHECK(r.status == 1);
  for (const char* id : {"inflection-stray-comma", "inflection-unknown-construction",
                         "comment-swallows-definitions", "unknown-package"}) {
    INFO(id);
    CHECK(r.err.find(std::string("error: ")) != std::string::npos);
    CHECK(std::regex_search(r.err, std::regex(std::string("error: [^\n]*\\[") + id + "\\]")));
  }
  // Warnings the ICSI reader has no say in stay warnings.
  CHECK(std::regex_search(r.err, std::regex("warning: [^\n]*\\[file-without-package\\]")));
}
