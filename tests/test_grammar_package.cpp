// The general grammar package (grammars/README.md): grammars/en-general, grammars/es-general
// and grammars/general hold the constructions, schemas, types and words every task grammar
// shares. The robot grammars must import it through their prefs files (so a task reuses it
// rather than copying it), the build must rebuild a robot table when any file of it changes,
// and no file of it may name a robot word, not even in a comment: what is the robot's lives
// in grammars/<lang>-robot, grammars/robot and tokens/<lang>-robot.tokens.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "ecgc/diagnostic.hpp"
#include "ecgc/load.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = CONSTRUE_SOURCE_DIR;
const fs::path kBinary = CONSTRUE_BINARY_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string real_path(const fs::path& p) {
  return fs::weakly_canonical(p).string();
}

// Every file ecgc reads for the prefs file, canonical.
std::set<std::string> files_read(const fs::path& prefs) {
  ecgc::Diagnostics diags;
  std::optional<ecgc::Project> project = ecgc::load_project(prefs.string(), diags);
  REQUIRE(project);
  CHECK(diags.error_count() == 0);
  std::set<std::string> out;
  for (std::uint32_t i = 0; i < project->sources.size(); ++i) {
    out.insert(real_path(std::string(project->sources.path(ecgc::FileId{i}))));
  }
  return out;
}

// The files of the general package for one language: its grammar folder, the
// language-independent folder, and its token file.
std::vector<fs::path> package_files(const std::string& lang) {
  std::vector<fs::path> out;
  for (const fs::path& dir :
       {kSource / "grammars" / (lang + "-general"), kSource / "grammars" / "general"}) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (e.is_regular_file()) out.push_back(e.path());
    }
  }
  out.push_back(kSource / "tokens" / (lang + "-general.tokens"));
  std::sort(out.begin(), out.end());
  return out;
}

// The words of a grammar, ontology, token or word-form file, its comments included (their
// examples must not be the robot's either), lower-cased; names are cut at `_`, `-`, digits
// and the capital of a new word (`RobotName` gives robot and name). A path (a blank-free
// run with a `/` in it, or a file name such as `en-robot.prefs`) names a file, not a word, and is
// skipped. Bytes above ASCII count as letters, so "empújala" is one word.
bool is_path(const std::string& run) {
  if (run.find('/') != std::string::npos) return true;
  static const std::set<std::string> kExtensions = {
      "md", "grm", "ont", "tokens", "ecgmorph", "morph", "prefs", "templates", "replies", "ecgt"};
  const std::size_t dot = run.rfind('.');
  return dot != std::string::npos && kExtensions.count(run.substr(dot + 1)) == 1;
}

void split_words(const std::string& run, std::vector<std::string>& out) {
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(word);
    word.clear();
  };
  for (std::size_t i = 0; i < run.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(run[i]);
    const bool upper = c >= 'A' && c <= 'Z';
    const bool lower = c >= 'a' && c <= 'z';
    if (!(upper || lower || c >= 0x80)) {
      flush();
      continue;
    }
    const bool after_lower = i > 0 && run[i - 1] >= 'a' && run[i - 1] <= 'z';
    if (upper && after_lower) flush();
    word += upper ? static_cast<char>(c - 'A' + 'a') : static_cast<char>(c);
  }
  flush();
}

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream runs(text);
  for (std::string run; runs >> run;) {
    // Quotes and brackets around a path do not make it a word.
    const std::size_t a = run.find_first_not_of("\"'(`[");
    const std::size_t b = run.find_last_not_of("\"'),.;:`]");
    if (a != std::string::npos && b != std::string::npos && a <= b &&
        is_path(run.substr(a, b - a + 1)))
      continue;
    split_words(run, out);
  }
  return out;
}

// The robot's words in both languages: its things and names, its verbs, its compass and
// units. None of them may occur in the general package.
const std::set<std::string> kRobotWords = {
    "robot",      "robots",     "box",     "boxes",   "push",    "pushes",  "pushed", "pushing",
    "shove",      "nudge",      "block",   "blocks",  "ball",    "balls",   "crate",  "crates",
    "cube",       "cylinder",   "pyramid", "wall",    "drive",   "stroll",  "crawl",  "turn",
    "turning",    "north",      "south",   "east",    "west",    "meter",   "meters", "metre",
    "centimeter", "inch",       "inches",  "caja",    "cajas",   "empujar", "empuja", "empuje",
    "empujes",    "empújala",   "bloque",  "bloques", "pelota",  "pelotas", "bola",   "robotes",
    "girar",      "gira",       "gire",    "voltear", "detente", "norte",   "oeste",  "metro",
    "metros",     "centímetro", "hiciste", "hizo",
};

std::vector<std::string> robot_words_in(const fs::path& file) {
  std::vector<std::string> found;
  for (const std::string& w : words_of(slurp(file))) {
    if (kRobotWords.count(w)) found.push_back(w);
  }
  return found;
}

}  // namespace

TEST_CASE("the robot grammars read every file of the general package", "[grammars][package]") {
  for (const std::string lang : {"en", "es"}) {
    const std::string name = lang + "-robot";
    const std::set<std::string> read = files_read(kSource / "grammars" / name / (name + ".prefs"));
    for (const fs::path& f : package_files(lang)) {
      INFO(name << " does not read " << f);
      CHECK(read.count(real_path(f)) == 1);
    }
    // And its own layer: the robot's meaning, ontology and words.
    for (const fs::path& f :
         {kSource / "grammars/robot/robot-meaning.grm", kSource / "grammars/robot/robot.ont",
          kSource / "tokens" / (name + ".tokens")}) {
      INFO(name << " does not read " << f);
      CHECK(read.count(real_path(f)) == 1);
    }
  }
}

// A second task on the same package: each solitaire grammar reads all of its language's
// package too, and its own layer (grammars/solitaire: the game's meaning, ontology and
// templates, one for both languages).
TEST_CASE("the solitaire grammars read every file of the general package", "[grammars][package]") {
  for (const std::string lang : {"en", "es"}) {
    const std::string name = lang + "-solitaire";
    const std::set<std::string> read = files_read(kSource / "grammars" / name / (name + ".prefs"));
    for (const fs::path& f : package_files(lang)) {
      INFO(name << " does not read " << f);
      CHECK(read.count(real_path(f)) == 1);
    }
    for (const fs::path& f : {kSource / "grammars/solitaire/solitaire-meaning.grm",
                              kSource / "grammars/solitaire/solitaire.ont",
                              kSource / "grammars/solitaire/solitaire.templates",
                              kSource / "tokens" / (name + ".tokens")}) {
      INFO(name << " does not read " << f);
      CHECK(read.count(real_path(f)) == 1);
    }
    // And nothing of the robot's.
    for (const std::string& f : read) {
      const std::string rel = fs::relative(f, real_path(kSource)).string();
      INFO(name << " reads " << rel);
      CHECK(rel.find("robot") == std::string::npos);
    }
  }
}

// grammars/CMakeLists.txt writes the files each table's build depends on; a file ecgc reads
// that is not among them could change without the table being rebuilt.
TEST_CASE("a task's table is rebuilt when any file it reads changes", "[grammars][package]") {
  for (const std::string name : {"en-robot", "es-robot", "en-solitaire", "es-solitaire"}) {
    const fs::path deps_file = kBinary / "grammars" / (name + ".deps");
    REQUIRE(fs::exists(deps_file));
    std::set<std::string> deps;
    std::istringstream lines(slurp(deps_file));
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty()) deps.insert(real_path(line));
    }
    for (const std::string& f : files_read(kSource / "grammars" / name / (name + ".prefs"))) {
      INFO(name << ": the build does not depend on " << f);
      CHECK(deps.count(f) == 1);
    }
  }
}

// The package on its own: a prefs file that names only its folders, its ontology and its
// words (and, since TABLE_PATH names one file, the robot's inflection table). Every
// construction, schema, type and token parent the package names must be its own: a
// reference into a task grammar is an error (undefined-type, token-type-missing, ...) and an
// import of a task package is unknown-import. What may be reported: constructions nothing
// in the package uses yet, and the robot table's inflections for robot constructions.
TEST_CASE("the general package compiles on its own", "[grammars][package]") {
  const std::set<std::string> allowed = {"unused-construction", "inflection-unknown-construction"};
  for (const std::string lang : {"en", "es"}) {
    const fs::path g = kSource / "grammars";
    std::string packages;
    for (const char* p : {"base", "nominal", "prepositions", "verbs", "argstruct", "clauses",
                          "commands", "utterance"})
      packages += "  " + lang + "-" + p + "\n";
    const fs::path prefs = fs::temp_directory_path() / ("construe-" + lang + "-general-" +
                                                        std::to_string(::getpid()) + ".prefs");
    std::ofstream(prefs) << "GRAMMAR_EXTENSIONS = grm\nPACKAGE_NAME ::==\n"
                         << packages << ";\nIMPORT_PATHS ::==\n  "
                         << (g / (lang + "-general")).string() << "\n  " << (g / "general").string()
                         << "\n;\nONTOLOGY_PATHS ::==\n  " << (g / "general/general.ont").string()
                         << "\n;\nMORPHOLOGY_PATH ::==\n  "
                         << (g / (lang + "-general") / (lang + "-general.ecgmorph")).string()
                         << "\n;\nTOKEN_PATH ::==\n  "
                         << (kSource / "tokens" / (lang + "-general.tokens")).string()
                         << "\n;\nTABLE_PATH = "
                         << (g / (lang + "-robot") / (lang + "-robot.morph")).string() << "\n";
    const test_support::Ran r =
        test_support::run(kBinary / "bin" / "ecgc", {"lint", prefs.string()});
    fs::remove(prefs);
    INFO(r.merged());
    CHECK(r.status == 0);
    CHECK(("\n" + r.merged()).find("\n0 error(s)") != std::string::npos);
    std::istringstream lines(r.merged());
    for (std::string line; std::getline(lines, line);) {
      if (line.find(": warning: ") == std::string::npos &&
          line.find(": error: ") == std::string::npos)
        continue;
      const std::size_t open = line.rfind('['), close = line.rfind(']');
      REQUIRE(open != std::string::npos);
      const std::string code = line.substr(open + 1, close - open - 1);
      INFO(line);
      CHECK(allowed.count(code) == 1);
    }
  }
}

TEST_CASE("the robot-word check reads comments too and skips paths", "[grammars][package]") {
  using V = std::vector<std::string>;
  CHECK(words_of("self.m.category <-- @box // a robot\n") ==
        V{"self", "m", "category", "box", "a", "robot"});
  CHECK(words_of("construction RobotNP\n") == V{"construction", "robot", "np"});
  CHECK(words_of("# caja\tempújala (docs/robot-semantics.md, en-robot.prefs)\n") ==
        V{"caja", "empújala"});
  CHECK(words_of("next_to :: RelationWordType\n") == V{"next", "to", "relation", "word", "type"});
}

TEST_CASE("no file of the general package names a robot word", "[grammars][package]") {
  for (const std::string lang : {"en", "es"}) {
    const std::vector<fs::path> files = package_files(lang);
    CHECK(files.size() >= 10);
    for (const fs::path& f : files) {
      const std::vector<std::string> found = robot_words_in(f);
      std::string list;
      for (const std::string& w : found)
        list += " " + w;
      INFO(f.string() << " names robot words:" << list);
      CHECK(found.empty());
    }
  }
}
