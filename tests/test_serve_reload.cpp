// A served grammar built from its files by ecgc: the grammar browser with source locations
// and lint diagnostics, and live reload: a saved file rebuilds the table for new requests,
// sessions go on in their worlds, a grammar with errors keeps the last good table.
#include <fstream>

#include "test_serve_support.hpp"

using namespace serve_test;

namespace {

json status_of(unsigned short port) {
  return http(port, "GET", "/api/status").data().at("grammars").at(0);
}

void append(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::app) << text;
}

std::string line_of(const fs::path& file, int n) {
  std::ifstream in(file);
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) {
  }
  return line;
}

}  // namespace

TEST_CASE("serve: the grammar browser gives each definition with its source", "[serve][reload]") {
  TempFolder dir("browse");
  const fs::path prefs = copy_english_grammar(dir.path / "g");
  Served s({{"en", prefs, {}, {}}}, dir.path);
  const json g = http(s.port, "GET", "/api/grammar?lang=en").data();
  CHECK(g.at("generation") == 1);
  CHECK(g.at("build").at("ok") == true);
  REQUIRE(g.at("constructions").size() > 50);
  std::size_t located = 0;
  for (const char* kind : {"constructions", "schemas", "ontology"}) {
    for (const json& e : g.at(kind)) {
      if (!e.contains("location")) continue;
      ++located;
      const fs::path file = e.at("location").at("file").get<std::string>();
      const std::string line = line_of(file, e.at("location").at("line"));
      INFO(e.dump());
      CHECK(line.substr(e.at("location").at("column").get<std::size_t>() - 1,
                        e.at("name").get<std::string>().size()) == e.at("name"));
    }
  }
  CHECK(located > 100);
  // A construction with its parents, and its file through the source route.
  json verb;
  for (const json& e : g.at("constructions"))
    if (e.at("name") == "MotionVerbType") verb = e;
  REQUIRE(verb.is_object());
  CHECK(verb.at("kind").is_string());
  const Reply src =
      http(s.port, "GET",
           "/api/grammar/source?lang=en&file=" + verb.at("location").at("file").get<std::string>());
  REQUIRE(src.status == 200);
  CHECK(src.data().at("text").get<std::string>().find("construction MotionVerbType") !=
        std::string::npos);
  // Every file of the grammar is listed and readable; nothing else.
  CHECK(g.at("files").size() >= 10);
  for (const json& f : g.at("files"))
    CHECK(http(s.port, "GET", "/api/grammar/source?lang=en&file=" + f.get<std::string>()).status ==
          200);
}

TEST_CASE("serve: a saved file is picked up, and errors keep the last good table",
          "[serve][reload]") {
  TempFolder dir("reload");
  const fs::path prefs = copy_english_grammar(dir.path / "g");
  Served s({{"en", prefs, {}, {}}}, dir.path);
  const std::string sentence = "Robot1, push the blue package East!";
  CHECK(post(s.port, "/api/analyze", {{"sentence", sentence}}).data().at("ok") == false);
  const std::string id = post(s.port, "/api/sessions", {{"lang", "en"}}).data().at("id");
  CHECK(
      post(s.port, "/api/sessions/" + id + "/say", {{"utterance", "Robot1, move to location 1 2!"}})
          .data()
          .at("status") == "done");
  CHECK(s.bench->check_files().empty());  // nothing changed yet

  // A new word for a box in the token file.
  append(dir.path / "g" / "tokens" / "en-robot.tokens",
         "package :: CountNounType :: self.m.category <-- @box\n");
  const auto report = s.bench->check_files();
  REQUIRE(report.size() == 1);
  CHECK(report.front().find("rebuilt") != std::string::npos);
  CHECK(status_of(s.port).at("generation") == 2);
  CHECK(post(s.port, "/api/analyze", {{"sentence", sentence}}).data().at("ok") == true);
  // The session goes on in its world with the new grammar.
  const json said = post(s.port, "/api/sessions/" + id + "/say", {{"utterance", sentence}}).data();
  CHECK(said.at("status") == "done");
  CHECK(said.at("turn") == 2);

  // A construction with an error: the diagnostics are shown, the last good table serves on.
  const fs::path verbs = dir.path / "g" / "grammars" / "en-general" / "verbs.grm";
  append(verbs, "\nconstruction Broken\n  subcase of NoSuchConstruction\n");
  s.bench->check_files();
  const json bad = status_of(s.port);
  CHECK(bad.at("generation") == 2);
  CHECK(bad.at("build").at("ok") == false);
  CHECK(bad.at("build").at("serving_last_good") == true);
  CHECK(bad.at("build").at("errors").get<int>() >= 1);
  const json diags = http(s.port, "GET", "/api/grammar/diagnostics?lang=en").data();
  bool named = false;
  for (const json& d : diags.at("diagnostics"))
    named = named ||
            (d.at("severity") == "error" &&
             fs::weakly_canonical(d.at("file").get<std::string>()) == fs::weakly_canonical(verbs));
  CHECK(named);
  const json src = http(s.port, "GET", "/api/grammar/source?lang=en&file=" + verbs.string()).data();
  CHECK(!src.at("diagnostics").empty());
  CHECK(post(s.port, "/api/analyze", {{"sentence", sentence}}).data().at("ok") == true);
  CHECK(post(s.port, "/api/sessions/" + id + "/say", {{"utterance", "where is the green box?"}})
            .data()
            .at("status") == "answered");

  // Fixed again: a new table.
  std::string text = slurp(verbs);
  text.erase(text.find("\nconstruction Broken"));
  std::ofstream(verbs, std::ios::trunc) << text;
  s.bench->check_files();
  CHECK(status_of(s.port).at("generation") == 3);
  CHECK(status_of(s.port).at("build").at("ok") == true);
}

TEST_CASE("serve: the watcher rebuilds on its own and re-runs the corpus", "[serve][reload]") {
  TempFolder dir("watch");
  const fs::path prefs = copy_english_grammar(dir.path / "g");
  fs::create_directories(dir.path / "corpus");
  std::ofstream(dir.path / "corpus" / "small.corpus")
      << "=== push\n> Robot1, push the blue box East!\nstatus: done\n\n"
         "=== package\n> Robot1, push the blue package East!\nstatus: done\n";
  Served s({{"en", prefs, {}, dir.path / "corpus"}}, dir.path);
  s.bench->watch(std::chrono::milliseconds(50));
  append(dir.path / "g" / "tokens" / "en-robot.tokens",
         "package :: CountNounType :: self.m.category <-- @box\n");
  json st;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    st = status_of(s.port);
  } while ((st.at("generation") != 2 || st.at("corpus").at("state") != "done") &&
           std::chrono::steady_clock::now() < deadline);
  CHECK(st.at("generation") == 2);
  REQUIRE(st.at("corpus").at("state") == "done");
  CHECK(st.at("corpus").at("reason") == "the grammar changed");
  CHECK(st.at("corpus").at("total") == 2);
  CHECK(st.at("corpus").at("passed") == 2);
}
