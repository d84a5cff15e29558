// A grammar engineer adds a colour, a noun or a motion verb with one token line
// (grammars/en-robot/README.md and grammars/es-robot/README.md, "Adding a word"): the
// grammar and its token file are copied to a temporary folder, ONE line is appended to
// the copied token file, ecgc builds the copy (--Werror) and the analyzer understands a
// sentence with the new word, which the shipped grammar does not know. Also: `ecgc lint`
// on both grammars reports no error and no warning.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/table/table.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using construe::AnalysisResult;
using construe::Analyzer;
using construe::Table;

namespace {

const fs::path kSource = CONSTRUE_SOURCE_DIR;
const fs::path kBinary = CONSTRUE_BINARY_DIR;

// Distinct per process and call: ctest may run the test cases in parallel.
std::string unique_suffix() {
  static std::random_device device;
  return std::to_string(device()) + "-" + std::to_string(device());
}

struct Run {
  int status = -1;
  std::string output;
};

// Runs ecgc with the arguments (a command line split into words); stdout and stderr
// together, also written to the file `log` for a failing test's message.
Run ecgc(const std::string& args, const fs::path& log) {
  const test_support::Ran ran = test_support::run_line(kBinary / "bin" / "ecgc", args);
  std::ofstream(log, std::ios::binary) << ran.merged();
  return Run{ran.status, ran.merged()};
}

// A private copy of grammars/ (NAME, the general package it imports, grammars/robot) and
// tokens/, laid out as in the source tree (the prefs file names ../robot/... and
// ../../tokens/NAME.tokens).
class GrammarCopy {
 public:
  explicit GrammarCopy(const std::string& name) : name_(name) {
    root_ = fs::temp_directory_path() / ("construe-extend-" + name + "-" + unique_suffix());
    fs::remove_all(root_);
    fs::create_directories(root_);
    fs::copy(kSource / "grammars", root_ / "grammars", fs::copy_options::recursive);
    fs::copy(kSource / "tokens", root_ / "tokens", fs::copy_options::recursive);
  }
  ~GrammarCopy() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  fs::path tokens() const { return root_ / "tokens" / (name_ + ".tokens"); }
  fs::path prefs() const { return root_ / "grammars" / name_ / (name_ + ".prefs"); }
  fs::path table() const { return root_ / (name_ + ".ecgt"); }
  const fs::path& root() const { return root_; }

  void add_token_line(const std::string& line) {
    std::ofstream out(tokens(), std::ios::app);
    out << line << "\n";
  }
  Run build() {
    return ecgc("build \"" + prefs().string() + "\" -o \"" + table().string() + "\" --Werror",
                root_ / "ecgc.log");
  }

 private:
  std::string name_;
  fs::path root_;
};

// An analysis with the table its SemSpec refers to.
struct Analysed {
  std::unique_ptr<Table> table;
  AnalysisResult result;
  const AnalysisResult* operator->() const { return &result; }
};

Analysed analyze(const fs::path& table_file, const std::string& sentence) {
  auto t = Table::open(table_file.string());
  REQUIRE(t);
  Analysed out{std::make_unique<Table>(std::move(t).value()), {}};
  Analyzer a(*out.table);
  out.result = a.analyze(sentence);
  return out;
}

std::string shipped(const std::string& name) {
  return (kBinary / "share" / (name + ".ecgt")).string();
}

struct Case {
  std::string grammar, what, line, sentence;
  std::vector<std::string> facts;
};

const std::vector<Case> kCases = {
    {"en-robot",
     "a colour",
     "violet :: ColorAdjType :: self.m.value <-- @violet",
     "Robot1, push the violet box north!",
     {"m.content.theme.color = @violet", "m.content.theme.category = @box"}},
    {"en-robot",
     "a noun",
     "crate :: CountNounType :: self.m.category <-- @crate",
     "which crates are near the red crate?",
     {"m.content.protagonist.category = @crate", "m.content.protagonist.number = @plural",
      "m.content.location.landmark.category = @crate", "m.content.location.landmark.color = @red"}},
    {"en-robot",
     "a motion verb",
     "roll :: MotionVerbType :: self.m.actionary <-- @roll",
     "Robot1, roll slowly to the green box!",
     {"m.content is Motion", "m.content.actionary = @roll", "m.content.speed = @slow",
      "m.content.goal.landmark.color = @green"}},
    {"es-robot",
     "a colour",
     "dorado :: ColorAdjType :: self.m.value <-- @gold",
     "Robot1, empuja la caja dorada al norte!",
     {"m.content.theme.color = @gold", "m.content.theme.category = @box"}},
    {"es-robot",
     "a noun",
     "cilindro :: CountNounType :: self.m.category <-- @cylinder",
     "¿cuántos cilindros están cerca del cilindro rojo?",
     {"m.asked = @how_many", "m.content.protagonist.category = @cylinder",
      "m.content.location.landmark.category = @cylinder",
      "m.content.location.landmark.color = @red",
      "m.content.location.landmark.gender = @masculine"}},
    {"es-robot",
     "a motion verb",
     "rodar :: MotionVerbType :: self.m.actionary <-- @roll",
     "Robot1, rueda lentamente a la caja verde!",
     {"m.content is Motion", "m.content.actionary = @roll", "m.content.speed = @slow"}},
};

}  // namespace

TEST_CASE("one token line adds a colour, a noun or a motion verb", "[grammars][extend]") {
  for (const Case& c : kCases) {
    SECTION(c.grammar + ": " + c.what) {
      // The shipped grammar does not know the word.
      Analysed before = analyze(shipped(c.grammar), c.sentence);
      CHECK_FALSE(before->ok);
      CHECK_FALSE(before->unknown_words.empty());

      GrammarCopy copy(c.grammar);
      copy.add_token_line(c.line);
      Run built = copy.build();
      INFO(built.output);
      REQUIRE(built.status == 0);
      Analysed after = analyze(copy.table(), c.sentence);
      INFO(c.sentence);
      REQUIRE(after->ok);
      CHECK(after->unknown_words.empty());
      for (const std::string& f : c.facts) {
        auto why = construe::corpus::check_fact(after->analyses.front().semspec, f);
        INFO(f);
        CHECK_FALSE(why);
      }
    }
  }
}

TEST_CASE("Spanish agreement holds for a word added by a token line", "[grammars][extend]") {
  GrammarCopy copy("es-robot");
  copy.add_token_line("cilindro :: CountNounType :: self.m.category <-- @cylinder");
  Run built = copy.build();
  INFO(built.output);
  REQUIRE(built.status == 0);
  CHECK(analyze(copy.table(), "muévete al cilindro rojo")->ok);
  CHECK_FALSE(analyze(copy.table(), "muévete al cilindro roja")->ok);
  CHECK_FALSE(analyze(copy.table(), "muévete a la cilindro")->ok);
}

// The word-form dictionary must list the new word: the lexicon does not retry an unlisted
// word as its own lemma, so a token line alone leaves such a word unknown, and ecgc warns.
TEST_CASE("a token line for a word the dictionary lacks is reported", "[grammars][extend]") {
  GrammarCopy copy("en-robot");
  copy.add_token_line("teal :: ColorAdjType :: self.m.value <-- @turquoise");
  Run built = copy.build();
  CHECK(built.status != 0);
  CHECK(built.output.find("token-without-morphology") != std::string::npos);
}

TEST_CASE("ecgc lint: the robot and solitaire grammars are clean", "[grammars][lint]") {
  for (const char* g : {"en-robot", "es-robot", "en-solitaire", "es-solitaire"}) {
    fs::path prefs = kSource / "grammars" / g / (std::string(g) + ".prefs");
    fs::path log = fs::temp_directory_path() /
                   ("construe-lint-" + std::string(g) + "-" + unique_suffix() + ".log");
    Run r = ecgc("lint --summary \"" + prefs.string() + "\"", log);
    fs::remove(log);
    INFO(g << ": " << r.output);
    CHECK(r.status == 0);
    CHECK(r.output.find("0 error(s), 0 warning(s)") != std::string::npos);
  }
}
