// The corpus of bad (and a few good) non-.grm files in tests/data/files_bad/<kind>/, each
// compared with its golden NAME.expected (format: tests/data/files_bad/README.md).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ecgc/checks.hpp"
#include "ecgc/load.hpp"
#include "ecgc/parse.hpp"
#include "ecgc/replies.hpp"
#include "test_ecgc_files_support.hpp"

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

namespace {

const fs::path kCorpus = fs::path(CONSTRUE_SOURCE_DIR) / "tests/data/files_bad";

struct Kind {
  const char* folder;
  const char* extension;
};

constexpr Kind kKinds[] = {
    {"ontology", ".ont"},    {"tokens", ".tokens"},     {"ecgmorph", ".ecgmorph"},
    {"table", ".morph"},     {"mappings", ".mappings"}, {"prefs", ".prefs"},
    {"replies", ".replies"},
};

// A reply case is its own lines on top of a grammar's whole reply file, so that it can
// have one defect: "# base: en-robot" appends grammars/en-robot/en-robot.replies, and
// "minus: PREFIX" leaves out the base's lines that start with PREFIX.
std::string with_base(std::string text) {
  const std::string tag = "# base: ";
  if (text.rfind(tag, 0) != 0) return text;
  std::string first = text.substr(tag.size(), text.find('\n') - tag.size());
  std::string minus;
  if (const std::size_t at = first.find(" minus: "); at != std::string::npos) {
    minus = first.substr(at + 8);
    first = first.substr(0, at);
  }
  std::ifstream in(fs::path(CONSTRUE_SOURCE_DIR) / "grammars" / first / (first + ".replies"));
  REQUIRE(in);
  std::string line;
  while (std::getline(in, line)) {
    if (minus.empty() || line.rfind(minus, 0) != 0) text += line + "\n";
  }
  return text;
}

// Parses one corpus file the way its kind is read and returns the diagnostics summary.
Strings diagnose(const Kind& kind, const fs::path& path) {
  std::string name = path.filename().string();
  if (std::string_view(kind.folder) == "prefs") {
    ecgc::Diagnostics diags;
    auto project = ecgc::load_project(path.string(), diags);
    REQUIRE(project);
    return files_test::summary(diags, project->sources);
  }
  files_test::Parsed p;
  std::string text;
  REQUIRE(ecgc::read_file(path.string(), text));
  if (std::string_view(kind.folder) == "replies") {
    ecgc::Project project;
    ecgc::Diagnostics diags;
    project.replies = project.sources.add(path.string(), with_base(std::move(text)));
    ecgc::compile_replies(project, ecgc::Grammar{}, diags);
    return files_test::summary(diags, project.sources, *project.replies);
  }
  files_test::add(p, std::move(text), path.string());
  std::string_view k = kind.folder;
  if (k == "ontology") {
    ecgc::parse_ontology(p.file, p.sources, p.diags, name.starts_with("combined-"));
  } else if (k == "tokens") {
    ecgc::parse_tokens(p.file, p.sources, p.diags);
  } else if (k == "ecgmorph") {
    ecgc::parse_morph_dictionary(p.file, p.sources, p.diags);
  } else if (k == "table") {
    ecgc::parse_inflection_table(p.file, p.sources, p.diags);
  } else {
    ecgc::parse_mappings(p.file, p.sources, p.diags);
  }
  return files_test::summary(p);
}

Strings read_expected(const fs::path& path) {
  std::ifstream in(path);
  Strings out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    out.push_back(line);
  }
  return out;
}

std::string check_of(const std::string& summary_line) {
  return summary_line.substr(0, summary_line.find(' '));
}

}  // namespace

TEST_CASE("golden: every corpus file gives exactly its expected diagnostics", "[files][golden]") {
  REQUIRE(fs::is_directory(kCorpus));
  std::size_t files = 0;
  std::set<std::string> seen_checks;
  for (const Kind& kind : kKinds) {
    fs::path folder = kCorpus / kind.folder;
    REQUIRE(fs::is_directory(folder));
    std::vector<fs::path> inputs;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.is_regular_file() && entry.path().extension() == kind.extension) {
        inputs.push_back(entry.path());
      } else if (entry.is_regular_file()) {
        CHECK(entry.path().extension() == ".expected");
      }
    }
    std::sort(inputs.begin(), inputs.end());
    for (const fs::path& input : inputs) {
      fs::path expected = fs::path(input).replace_extension(".expected");
      INFO(input.string());
      REQUIRE(fs::exists(expected));
      Strings got = diagnose(kind, input);
      CHECK(got == read_expected(expected));
      for (const std::string& line : got)
        seen_checks.insert(check_of(line));
      ++files;
    }
  }
  CHECK(files >= 100);
  // Every id these readers emit is exercised by at least one corpus file.
  for (const char* id : {"empty-import-path",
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
                         "ontology-unknown-character",
                         "prefs-bad-value",
                         "prefs-repeated-setting",
                         "prefs-syntax",
                         "reply-duplicate",
                         "reply-missing-wording",
                         "reply-syntax",
                         "reply-unknown-feature",
                         "reply-unknown-name",
                         "reply-unknown-slot",
                         "token-bad-format",
                         "unknown-character",
                         "unterminated-comment",
                         "unterminated-string"}) {
    INFO(id);
    CHECK(seen_checks.count(id) == 1);
    CHECK(ecgc::find_check(id) != nullptr);
  }
}

TEST_CASE("golden: every expected file has its input", "[files][golden]") {
  for (const Kind& kind : kKinds) {
    for (const auto& entry : fs::directory_iterator(kCorpus / kind.folder)) {
      if (entry.path().extension() != ".expected") continue;
      INFO(entry.path().string());
      CHECK(fs::exists(fs::path(entry.path()).replace_extension(kind.extension)));
    }
  }
}
