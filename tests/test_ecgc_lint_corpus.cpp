// The corpus of bad grammars in tests/lint (format: tests/lint/README.md): every case gives
// exactly its golden diagnostics, and every check of the catalogue is exercised by a golden
// file and documented in docs/lint.md.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>

#include "ecgc/checks.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"
#include "test_ecgc_lint_support.hpp"

using namespace lint_test;

namespace {

std::vector<fs::path> sorted_entries(const fs::path& dir, bool want_dirs, std::string_view ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (want_dirs ? e.is_directory() : (e.is_regular_file() && e.path().extension() == ext)) {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Strings check_single_file(const fs::path& grm) {
  ecgc::Diagnostics diags;
  std::optional<ecgc::Project> project = ecgc::load_single_file(grm.string(), diags);
  REQUIRE(project);
  ecgc::Grammar g = ecgc::resolve(*project, diags);
  return summary(diags, project->sources, grm.parent_path());
}

// What `ecgc lint` reports, or with `build` what `ecgc build` reports (lowering runs only
// when resolution found no error, as there).
Strings check_project(const fs::path& dir, bool build) {
  ecgc::Diagnostics diags;
  std::optional<ecgc::Project> project =
      ecgc::load_project((dir / "project.prefs").string(), diags);
  REQUIRE(project);
  ecgc::Grammar g = ecgc::resolve(*project, diags);
  if (build && !diags.has_errors()) {
    ecgc::TableSummary table;
    ecgc::build_table(g, *project, diags, table);
  }
  return summary(diags, project->sources, dir);
}

// Every golden file of this corpus and of the file-reader corpus, by path.
std::vector<fs::path> all_golden_files() {
  std::vector<fs::path> out;
  for (const fs::path& root : {kLintDir, fs::path(CONSTRUE_SOURCE_DIR) / "tests/data/files_bad"}) {
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.is_regular_file() && e.path().extension() == ".expected") out.push_back(e.path());
    }
  }
  return out;
}

}  // namespace

TEST_CASE("lint corpus: each single file gives exactly its one golden diagnostic",
          "[lint][golden]") {
  std::vector<fs::path> inputs = sorted_entries(kLintDir / "files", false, ".grm");
  CHECK(inputs.size() >= 30);
  for (const fs::path& grm : inputs) {
    INFO(grm.filename().string());
    fs::path expected = fs::path(grm).replace_extension(".expected");
    REQUIRE(fs::exists(expected));
    Strings want = read_expected(expected);
    CHECK(want.size() == 1);  // one defect, one diagnostic: nothing cascades
    CHECK(check_single_file(grm) == want);
  }
  for (const fs::path& e : sorted_entries(kLintDir / "files", false, ".expected")) {
    INFO(e.string());
    CHECK(fs::exists(fs::path(e).replace_extension(".grm")));
  }
}

TEST_CASE("lint corpus: each project gives exactly its golden diagnostics", "[lint][golden]") {
  std::vector<fs::path> cases = sorted_entries(kLintDir / "projects", true, "");
  CHECK(cases.size() >= 20);
  for (const fs::path& dir : cases) {
    INFO(dir.filename().string());
    bool build = fs::exists(dir / "build.expected");
    REQUIRE(build != fs::exists(dir / "lint.expected"));
    Strings want = read_expected(dir / (build ? "build.expected" : "lint.expected"));
    // One defect each; the base the others extend has none.
    CHECK(want.size() == (dir.filename() == "base" ? 0u : 1u));
    CHECK(check_project(dir, build) == want);
  }
}

TEST_CASE("lint corpus: generated inputs give exactly their golden diagnostics", "[lint][golden]") {
  // Inputs too large to keep in the repository, written here; goldens in tests/lint/generated.
  files_test::TempDir tmp;
  std::string text = "package lint\n";
  for (int i = 0; i <= 16384; ++i)
    text += "general construction C" + std::to_string(i) + "\n";
  fs::path grm = tmp.write("too-many-definitions.grm", text);
  CHECK(check_single_file(grm) ==
        read_expected(kLintDir / "generated/too-many-definitions.expected"));
  // A comment line one byte over kMaxLineBytes after a definition: the file is not read.
  fs::path wide = tmp.write("line-too-long.grm",
                            "package lint\nschema Thing\n// " + std::string(16384 - 2, 'x') + "\n");
  CHECK(check_single_file(wide) == read_expected(kLintDir / "generated/line-too-long.expected"));
}

TEST_CASE("every catalogue id has a golden file and an entry in docs/lint.md", "[lint][golden]") {
  std::set<std::string> in_golden;
  for (const fs::path& f : all_golden_files()) {
    for (const std::string& line : read_expected(f))
      in_golden.insert(check_of(line));
  }
  std::string doc = slurp(fs::path(CONSTRUE_SOURCE_DIR) / "docs/lint.md");
  // Entries are headed `### \`id\`` (docs/lint.md explains the layout).
  std::set<std::string> documented;
  std::regex heading(R"(\n### `([a-z0-9-]+)`)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), heading);
       it != std::sregex_iterator(); ++it) {
    documented.insert((*it)[1].str());
  }
  std::set<std::string> catalogue;
  for (const ecgc::CheckInfo& c : ecgc::check_catalogue()) {
    catalogue.insert(std::string(c.id));
    INFO(c.id);
    CHECK(in_golden.count(std::string(c.id)) == 1);
    CHECK(documented.count(std::string(c.id)) == 1);
  }
  // No golden file or doc entry names an id the catalogue lacks.
  for (const std::string& id : in_golden) {
    INFO("golden: " << id);
    CHECK(catalogue.count(id) == 1);
  }
  for (const std::string& id : documented) {
    INFO("docs/lint.md: " << id);
    CHECK(catalogue.count(id) == 1);
  }
}

TEST_CASE("docs/lint.md gives each check the catalogue's severity", "[lint][docs]") {
  std::string doc = slurp(fs::path(CONSTRUE_SOURCE_DIR) / "docs/lint.md");
  for (const ecgc::CheckInfo& c : ecgc::check_catalogue()) {
    INFO(c.id);
    std::string head = "\n### `" + std::string(c.id) + "`";
    std::size_t at = doc.find(head);
    REQUIRE(at != std::string::npos);
    std::size_t next = doc.find("\n### ", at + 1);
    std::string entry = doc.substr(at, next == std::string::npos ? next : next - at);
    std::string severity = c.severity == ecgc::Severity::Error ? "error" : "warning";
    CHECK(entry.find("Severity: " + severity) != std::string::npos);
  }
}

// An id written at a report is looked up when ecgc is compiled: one missing from the table
// does not compile. These hold at compile time too.
static_assert(ecgc::CheckRef("undefined-type").check() == ecgc::CheckId::UndefinedType);
static_assert(ecgc::check_name(ecgc::CheckId::LineTooLong) == "line-too-long");
static_assert(!ecgc::find_check_id("undefined-types"));

TEST_CASE("each check's id, enum value and table entry agree", "[lint][catalogue]") {
  std::size_t i = 0;
  for (const ecgc::CheckInfo& c : ecgc::check_catalogue()) {
    INFO(c.id);
    CHECK(static_cast<std::size_t>(c.check) == i++);
    CHECK(ecgc::find_check_id(c.id) == c.check);
    CHECK(ecgc::check_name(c.check) == c.id);
    CHECK(ecgc::CheckRef(std::string_view(c.id)).check() == c.check);
  }
  CHECK_THROWS_AS(ecgc::CheckRef(std::string_view("no-such-check")), std::invalid_argument);
}

TEST_CASE("no check id is compared as text outside the catalogue", "[lint][catalogue]") {
  // Ids are compared as CheckId; the catalogue's lookup is the one place they are text.
  std::set<std::string> ids;
  for (const ecgc::CheckInfo& c : ecgc::check_catalogue())
    ids.insert(std::string(c.id));
  const std::regex compared(R"re((==|!=)\s*"([a-z0-9-]+)"|"([a-z0-9-]+)"\s*(==|!=))re");
  for (const auto& e : fs::recursive_directory_iterator(fs::path(CONSTRUE_SOURCE_DIR) / "ecgc")) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    const std::string text = slurp(e.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), compared);
         it != std::sregex_iterator(); ++it) {
      const std::string id = (*it)[2].matched ? (*it)[2].str() : (*it)[3].str();
      INFO(e.path().string() << ": " << it->str());
      CHECK(ids.count(id) == 0);
    }
  }
}

TEST_CASE("ignore keeps an identical inherited constraint out, as in the ICSI reader",
          "[lint][build]") {
  // Clause binds its meaning (a Giving) to the verb's; MoveClause binds the verb's meaning to
  // a Moving it evokes instead, and writes `ignore` for the inherited binding. The ICSI
  // reader's constraint sets compare constraints without their ignore flag, so the parent's
  // copy is not inherited and the subcase builds (base_old's ActiveDitransitiveCauseMotion).
  files_test::TempDir tmp;
  const std::string base = (kLintDir / "projects/base").string();
  tmp.write("project.prefs", "PACKAGE_NAME ::==\n  base\n  case\n;\nIMPORT_PATHS ::==\n  " + base +
                                 "/grammar\n  ./grammar\n;\nONTOLOGY_PATHS ::==\n  " + base +
                                 "/base.ont\n;\nTOKEN_PATH ::==\n  " + base +
                                 "/base.tokens\n;\nMORPHOLOGY_PATH ::==\n  " + base +
                                 "/base.ecgmorph\n;\nTABLE_PATH = " + base + "/base.morph\n");
  const std::string grammar =
      "package case\nimport base\n"
      "schema Event\n  roles\n    agent: @entity\n"
      "schema Giving\n  subcase of Event\n"
      "schema Moving\n  subcase of Event\n"
      "general construction Verb\n  subcase of Word\n  meaning: Event\n"
      "construction Acts\n  subcase of Verb\n  form\n    constraints\n"
      "      self.f.orth <-- \"acts\"\n"
      "general construction Clause\n  subcase of Word\n  constructional\n    constituents\n"
      "      v: Verb\n  meaning: Giving\n    constraints\n      self.m <--> v.m\n"
      "construction MoveClause\n  subcase of Clause\n  meaning\n    evokes Moving as g\n"
      "    constraints\n      ignore self.m <--> v.m\n      g <--> v.m\n";
  tmp.write("grammar/case.grm", grammar);
  CHECK(check_project(tmp.path(), true).empty());
  // Without the `ignore` line the inherited binding stays, and the subcase cannot be built.
  std::string without = grammar;
  without.erase(without.find("      ignore self.m <--> v.m\n"), 29);
  tmp.write("grammar/case.grm", without);
  CHECK(check_project(tmp.path(), true) == Strings{"constraints-do-not-unify grammar/case.grm:26"});
}
