// The loader on the public ICSI projects in ../shared/ecg-grammars (skipped when absent):
// every count is checked against an independent count of the files made with simple string
// code here, and the only diagnostics of the file readers are the justified warnings listed.
#include <catch2/catch.hpp>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ecgc/load.hpp"
#include "test_ecgc_files_support.hpp"

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

namespace {

// The check ids the file readers and the loader emit (the .grm parser's are not ours).
const std::set<std::string> kReaderChecks{
    "empty-import-path",
    "ignored-ontology-file",
    "ignored-prefs-line",
    "inflection-bad-format",
    "inflection-in-one-section",
    "inflection-repeated-key",
    "invalid-utf8",
    "mapping-bad-format",
    "mapping-repeated",
    "missing-file",
    "missing-table-path",
    "morph-bad-format",
    "ontology-line-dropped",
    "ontology-syntax",
    "prefs-bad-value",
    "prefs-repeated-setting",
    "prefs-syntax",
    "token-bad-format",
};

Strings lines_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  Strings out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

std::string trimmed(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Lines that are neither blank nor comments starting with `comment`.
std::size_t entry_lines(const std::string& path, const std::string& comment) {
  std::size_t n = 0;
  for (const std::string& line : lines_of(path)) {
    std::string t = trimmed(line);
    if (!t.empty() && (comment.empty() || t.rfind(comment, 0) != 0)) ++n;
  }
  return n;
}

// `(type` outside `//` comments (the published ontologies have no block comments).
std::size_t ontology_types(const std::string& path) {
  std::size_t n = 0;
  for (std::string line : lines_of(path)) {
    line = line.substr(0, line.find("//"));
    for (std::size_t at = line.find("(type"); at != std::string::npos;
         at = line.find("(type", at + 1)) {
      ++n;
    }
  }
  return n;
}

std::size_t grammar_files(const std::string& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() >= 3 && name.ends_with("grm")) ++n;
  }
  return n;
}

// The lines of a prefs block, as a person would count them.
std::size_t block_items(const std::string& prefs, const std::string& key) {
  std::size_t n = 0;
  bool in = false;
  for (const std::string& line : lines_of(prefs)) {
    std::string t = trimmed(line);
    if (t.rfind(key + " ::==", 0) == 0) {
      in = true;
    } else if (in && t == ";") {
      in = false;
    } else if (in && !t.empty()) {
      ++n;
    }
  }
  return n;
}

struct Loaded {
  std::optional<ecgc::Project> project;
  ecgc::Diagnostics diags;
  Strings reader_diagnostics;  // `check-id file:line` for the ids of kReaderChecks
};

Loaded load(const std::string& prefs) {
  Loaded l;
  l.project = ecgc::load_project(prefs, l.diags);
  REQUIRE(l.project);
  l.diags.sort_and_dedupe(l.project->sources);
  for (const ecgc::Diagnostic& d : l.diags.items()) {
    const std::string check(ecgc::check_name(d.check));
    if (kReaderChecks.count(check) == 0) continue;
    std::string path(l.project->sources.path(d.span.file));
    l.reader_diagnostics.push_back(check + " " + fs::path(path).filename().string() + ":" +
                                   std::to_string(l.project->sources.line_col(d.span).line));
  }
  return l;
}

std::size_t type_count(const ecgc::Project& p) {
  std::size_t n = 0;
  for (const auto& o : p.ontologies)
    n += o.types.size();
  return n;
}

#define SKIP_WITHOUT_SHARED_GRAMMARS()                                                            \
  if (!files_test::have_shared_grammars()) {                                                      \
    WARN("skipped: " << files_test::shared_grammars() << " is absent (set CONSTRUE_SHARED_DIR)"); \
    return;                                                                                       \
  }

}  // namespace

TEST_CASE("icsi: compRobots.prefs", "[files][icsi]") {
  SKIP_WITHOUT_SHARED_GRAMMARS();
  const std::string g = files_test::shared_grammars();
  Loaded l = load(g + "/compRobots.prefs");
  const ecgc::Project& p = *l.project;
  // Each of these is justified: see docs/lint.md ("On the ICSI projects").
  CHECK(l.reader_diagnostics ==
        Strings{"prefs-repeated-setting compRobots.prefs:57", "mapping-repeated robot.mappings:23",
                "mapping-repeated robot.mappings:24", "inflection-repeated-key core.morph:12",
                "inflection-repeated-key core.morph:30"});
  for (const auto& d : l.diags.items()) {
    if (kReaderChecks.count(std::string(ecgc::check_name(d.check))))
      CHECK(d.severity == ecgc::Severity::Warning);
  }

  REQUIRE(p.groups.size() == 3);
  CHECK(p.groups[0].files.size() == grammar_files(g + "/compRobots"));
  CHECK(p.groups[1].files.size() == grammar_files(g + "/core"));
  CHECK(p.groups[2].files.size() == grammar_files(g + "/research"));
  CHECK(p.groups[0].files.size() == 10);

  REQUIRE(p.ontologies.size() == 3);
  for (const auto& o : p.ontologies)
    CHECK(o.combined);
  CHECK(p.ontologies[0].types.size() == ontology_types(g + "/compRobots/robot.ont"));
  CHECK(p.ontologies[1].types.size() == ontology_types(g + "/core/core.ont"));
  CHECK(p.ontologies[2].types.size() == ontology_types(g + "/research/research.ont"));
  // 452 distinct names + 8 built-ins = the 460 ontology types the ICSI analyzer counts.
  std::set<std::string> distinct;
  for (const auto& o : p.ontologies) {
    for (const auto& t : o.types)
      distinct.insert(t.name.text);
  }
  CHECK(distinct.size() == 452);

  REQUIRE(p.tokens.size() == 2);
  CHECK(p.tokens[0].entries.size() == entry_lines(g + "/compRobots/compRobots.tokens", "#"));
  CHECK(p.tokens[1].entries.size() == entry_lines(g + "/research/testing.tokens", "#"));
  CHECK(p.tokens[0].entries.size() + p.tokens[1].entries.size() == 185);

  REQUIRE(p.morphologies.size() == 2);
  CHECK(p.morphologies[0].forms.size() == entry_lines(g + "/core/celex.ecgmorph", "#"));
  CHECK(p.morphologies[1].forms.size() == entry_lines(g + "/compRobots/robot.ecgmorph", "#"));
  CHECK(p.morphologies[0].forms.size() == 72642);

  REQUIRE(p.inflections);
  std::size_t table_entries = 0;
  for (const std::string& line : lines_of(g + "/core/core.morph")) {
    table_entries += line.find("::") != std::string::npos ? 1 : 0;
  }
  CHECK(p.inflections->entries.size() == table_entries);
  REQUIRE(p.mappings);
  CHECK(p.mappings->mappings.size() == entry_lines(g + "/compRobots/robot.mappings", ""));

  CHECK(p.package_names.size() == block_items(g + "/compRobots.prefs", "PACKAGE_NAME"));
  CHECK(p.package_names.front() == "base");
  CHECK(p.example_sentences.size() == block_items(g + "/compRobots.prefs", "EXAMPLE_SENTENCES"));
  CHECK(p.example_sentences.size() == 20);
  CHECK_FALSE(p.parameters.robust);
  CHECK(p.parameters.beam_size == 10);  // set twice: 40, then 10
  CHECK(p.parameters.beam_width == 10);
  CHECK_FALSE(p.parameters.variable_beam);
  CHECK(p.parameters.num_analyses == 4);
  CHECK(p.parameters.multi_root_penalty == -3.0);
  CHECK(p.parameters.default_omission_prob == Approx(0.1));
  CHECK_FALSE(p.parameters.analyze_in_context);
}

TEST_CASE("icsi: core.prefs and research.prefs", "[files][icsi]") {
  SKIP_WITHOUT_SHARED_GRAMMARS();
  const std::string g = files_test::shared_grammars();
  Loaded core = load(g + "/core.prefs");
  CHECK(core.reader_diagnostics ==
        Strings{"inflection-repeated-key core.morph:12", "inflection-repeated-key core.morph:30"});
  REQUIRE(core.project->groups.size() == 1);
  CHECK(core.project->groups[0].files.size() == grammar_files(g + "/core"));
  REQUIRE(core.project->ontologies.size() == 1);
  CHECK_FALSE(core.project->ontologies[0].combined);  // one file: read as it is
  CHECK(type_count(*core.project) == ontology_types(g + "/core/core.ont"));
  CHECK(core.project->tokens.empty());
  CHECK(core.project->parameters.beam_size == 20);
  CHECK(core.project->example_sentences == Strings{"this one", "these ones"});

  Loaded research = load(g + "/research.prefs");
  CHECK(research.reader_diagnostics == core.reader_diagnostics);
  REQUIRE(research.project->groups.size() == 2);
  CHECK(research.project->groups[0].files.size() == grammar_files(g + "/research"));
  CHECK(research.project->ontologies.size() == 2);
  CHECK(type_count(*research.project) ==
        ontology_types(g + "/core/core.ont") + ontology_types(g + "/research/research.ont"));
  REQUIRE(research.project->tokens.size() == 1);
  CHECK(research.project->package_names == Strings{"core", "motion", "universal-schemas",
                                                   "universal-constructions", "utterance-text"});
  CHECK(research.project->sources.line_col(research.project->package_name_spans[1]).line == 10);
}

TEST_CASE("icsi: the whole compRobots project loads in well under a second", "[files][icsi]") {
  SKIP_WITHOUT_SHARED_GRAMMARS();
  // Processor time, not wall time: the machine is shared, and a busy moment must not fail it.
  std::clock_t start = std::clock();
  ecgc::Diagnostics diags;
  auto project = ecgc::load_project(files_test::shared_grammars() + "/compRobots.prefs", diags);
  double ms = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  REQUIRE(project);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  INFO("load compRobots.prefs: " << ms << " ms of processor time");
  CHECK(ms < 1000.0);  // measured: about 0.2 s
#else
  (void)ms;
#endif
}
