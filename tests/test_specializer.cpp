// The specializer on the ICSI compRobots grammar with a template file of ours: the engine is
// driven by templates alone, emits n-tuples that fit docs/ntuple.schema.json, and says what
// is missing when the templates do not cover a SemSpec.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "construe/analyzer/analyzer.hpp"
#include "construe/specializer/specializer.hpp"
#include "support/json_schema.hpp"
#include "support/tables.hpp"

using construe::Analyzer;
using construe::Specializer;
using nlohmann::json;

namespace {

const construe::Table* comp_robots_with_templates() {
  static std::optional<construe::Table> table = []() -> std::optional<construe::Table> {
    if (construe::testing::icsi_dir().empty()) return std::nullopt;
    std::string prefs = construe::testing::comp_robots_prefs_with(
        "TEMPLATE_PATH = " + std::string(CONSTRUE_SOURCE_DIR) +
        "/tests/data/templates/compRobots.templates");
    std::string diags;
    auto t = construe::testing::compile_table(prefs, &diags);
    if (!t) FAIL("compRobots with templates does not compile:\n" << diags);
    return t;
  }();
  return table ? &*table : nullptr;
}

json ntuple_of(const construe::Table& t, const std::string& sentence) {
  Analyzer analyzer(t);
  auto r = analyzer.analyze(sentence);
  REQUIRE(r.ok);
  auto s = Specializer::create(t);
  REQUIRE(s);
  json n = s.value().specialize(r.analyses.front().semspec, sentence);
  construe::strip_internal(n);
  return n;
}

}  // namespace

TEST_CASE("templates turn a compRobots SemSpec into a command n-tuple", "[specializer]") {
  const construe::Table* t = comp_robots_with_templates();
  if (!t) {
    WARN("../shared/ecg-grammars is absent: skipping the compRobots specializer tests");
    return;
  }
  json n = ntuple_of(*t, "robot1 , push the blue box north !");
  CHECK(n["predicate_type"] == "command");
  CHECK(n["return_type"] == "error_descriptor");
  CHECK(n["addressee"]["referent"] == "robot1");
  CHECK(n["process"]["kind"] == "caused_motion");
  CHECK(n["process"]["action"] == "push");
  CHECK(n["process"]["heading"] == "north");
  CHECK(n["process"]["acted_upon"]["type"] == "box");
  CHECK(n["process"]["acted_upon"]["color"] == "blue");
  CHECK(n["process"]["acted_upon"]["givenness"] == "definite");
  CHECK(construe::testing::validate(construe::testing::ntuple_schema(), n).empty());

  json m = ntuple_of(*t, "robot1 , move to the blue box !");
  CHECK(m["process"]["kind"] == "motion");
  CHECK(m["process"]["goal"]["relation"] == "at");
  CHECK(m["process"]["goal"]["object"]["color"] == "blue");
  CHECK(construe::testing::validate(construe::testing::ntuple_schema(), m).empty());
}

TEST_CASE(
    "a SemSpec the templates do not cover gives a not_understood n-tuple naming what is missing",
    "[specializer]") {
  const construe::Table* t = comp_robots_with_templates();
  if (!t) return;
  json n = ntuple_of(*t, "robot1 , if the box near the green box is red , push it south !");
  CHECK(n["predicate_type"] == "not_understood");
  REQUIRE(n["missing"].is_array());
  REQUIRE(!n["missing"].empty());
  CHECK(n["missing"][0].get<std::string>().find("process") != std::string::npos);
  // The utterance template fits; its required process does not: the reason the reply words.
  CHECK(n["reason"] == "required_field");
  CHECK(construe::testing::validate(construe::testing::ntuple_schema(), n).empty());
}

TEST_CASE("the specializer refuses a table without templates with a reason", "[specializer]") {
  if (construe::testing::icsi_dir().empty()) return;
  auto t = construe::testing::compile_table(construe::testing::icsi_dir() + "/core.prefs");
  REQUIRE(t);
  auto s = Specializer::create(*t);
  REQUIRE_FALSE(s);
  CHECK(s.error().message.find("TEMPLATE_PATH") != std::string::npos);
}

TEST_CASE("template files are checked against the grammar", "[specializer][lint]") {
  if (construe::testing::icsi_dir().empty()) return;
  auto write = [](const std::string& text) {
    std::string path =
        std::filesystem::temp_directory_path() /
        ("construe-bad-" + std::to_string(std::hash<std::string>{}(text)) + ".templates");
    std::ofstream(path) << text;
    return path;
  };
  struct Case {
    std::string text, check;
  };
  std::vector<Case> cases = {
      {"root m as utterance\ntemplate utterance for NoSuchSchema\n  x = 1\n",
       "template-unknown-type"},
      {"root m as nothing\n", "template-unknown-name"},
      {"root m as u\ntemplate u for DiscourseElement\n  x <- notARole as name\n",
       "template-unknown-role"},
      {"template u\n  x = 1\n", "template-syntax"},
      {"root m as u\ntemplate u\n  x <- content as name map nomap\n", "template-unknown-name"},
      {"root m as u\ntemplate u\n  x = {not json\n", "template-syntax"},
      {"root m as u\ntemplate u\n  when content is NoSuchType\n  x = 1\n", "template-unknown-type"},
      {"root m as u\ntemplate u\n  when content = @noSuchValue\n  x = 1\n",
       "template-unknown-type"},
  };
  for (const Case& c : cases) {
    std::string diags;
    auto t = construe::testing::compile_table(
        construe::testing::comp_robots_prefs_with("TEMPLATE_PATH = " + write(c.text)), &diags);
    INFO(c.text);
    CHECK_FALSE(t);
    CHECK(diags.find("[" + c.check + "]") != std::string::npos);
  }
}

TEST_CASE("the task's words in the templates are checked when they are loaded", "[specializer]") {
  if (construe::testing::icsi_dir().empty()) return;
  std::ifstream in(std::string(CONSTRUE_SOURCE_DIR) + "/tests/data/templates/compRobots.templates");
  const std::string base((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::pair<const char*, const char*> cases[] = {
      {"map discourse\n  \"general_type\" = 3\n", "unusable entry general_type"},
      {"map discourse\n  \"colour_first\" = true\n", "unusable entry colour_first"},
      {"map units\n  \"yard\" = 0.9144\n", "gives \"yard\" no length"},
      {"map discourse\n  \"one_takes\" = [\"color\", \"weight\"]\n",
       "names 'weight', which is not a descriptor qualifier"},
  };
  for (const auto& [extra, message] : cases) {
    const std::string path =
        (std::filesystem::temp_directory_path() /
         ("construe-task-" + std::to_string(std::hash<std::string>{}(extra)) + ".templates"))
            .string();
    std::ofstream(path) << base << "\n" << extra;
    auto t = construe::testing::compile_table(
        construe::testing::comp_robots_prefs_with("TEMPLATE_PATH = " + path));
    REQUIRE(t);
    auto s = Specializer::create(*t);
    INFO(extra);
    REQUIRE_FALSE(s);
    CHECK(s.error().message.find(message) != std::string::npos);
  }
  // Without the maps the templates still load, with no words.
  auto plain = Specializer::create(*comp_robots_with_templates());
  REQUIRE(plain);
  CHECK(plain.value().task().general_type.empty());
  CHECK(plain.value().task().units.empty());
}
