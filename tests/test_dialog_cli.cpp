// `ecg chat` as a process (build/bin/ecg): the seed dialog through a pipe, each reply and
// the world it leaves; bad turns that keep the session going; --json records; :save then
// --script gives the same transcript; --svg and --html files; clear failures.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using test_support::Ran;

fs::path temp(const std::string& what) {
  return fs::temp_directory_path() / ("ecg_chat_test_" + std::to_string(getpid()) + "_" + what);
}

using test_support::slurp;

fs::path source(const std::string& rel) {
  return fs::path(CONSTRUE_SOURCE_DIR) / rel;
}

// Runs `ecg chat ARGS` with `input` piped to its standard input.
Ran chat(const std::string& args, const std::string& input = "") {
  const fs::path exe = test_support::binary("ecg");
  REQUIRE(fs::exists(exe));
  return test_support::run_line(exe, "chat " + args, input);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}

std::vector<json> records(const std::string& text) {
  std::vector<json> out;
  for (const std::string& l : lines_of(text))
    out.push_back(json::parse(l));
  return out;
}

const json& object_in(const json& world, const std::string& name) {
  for (const json& o : world.at("objects")) {
    if (o.at("name") == name) return o;
  }
  FAIL("no object " << name);
  throw std::logic_error("unreachable");
}

void check_at(const json& world, const std::string& name, double x, double y, double tol = 0.05) {
  const json& o = object_in(world, name);
  INFO(name << " at " << o.at("x") << ", " << o.at("y"));
  CHECK(std::abs(o.at("x").get<double>() - x) < tol);
  CHECK(std::abs(o.at("y").get<double>() - y) < tol);
}

const std::string kSeed = "corpora/demo/seed-dialog.txt";

}  // namespace

TEST_CASE("ecg chat: the seed dialog through a pipe, reply by reply", "[dialog][cli]") {
  const Ran r = chat("", slurp(source(kSeed)));
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  const std::vector<std::string> got = lines_of(r.out);
  const std::vector<std::string> want =
      lines_of(slurp(source("tests/data/dialog/seed-transcript.txt")));
  // The rows of a :world table are compared up to the size column: positions come from
  // the physics and are checked with tolerances in the next test.
  auto comparable = [](const std::string& line) {
    const bool world_row = line.find("°") != std::string::npos;
    return world_row ? line.substr(0, 33) : line;
  };
  for (std::size_t i = 0; i < std::max(got.size(), want.size()); ++i) {
    INFO("transcript line " << i + 1);
    CHECK((i < got.size() ? comparable(got[i]) : "(missing)") ==
          (i < want.size() ? comparable(want[i]) : "(none)"));
  }
  // --script FILE replays the same.
  CHECK(chat("--script " + source(kSeed).string()).out == r.out);
}

TEST_CASE("ecg chat: the seed dialog leaves the world where it should", "[dialog][cli]") {
  const Ran r = chat("--json --script " + source(kSeed).string());
  REQUIRE(r.status == 0);
  std::vector<json> recs = records(r.out);
  // The English part ends at ":lang es"; the Spanish part runs on a fresh world.
  auto lang = std::find_if(recs.begin(), recs.end(),
                           [](const json& j) { return j.value("command", "") == ":lang es"; });
  REQUIRE(lang != recs.end());
  auto last_world = [](auto from, auto to) {
    json w;
    for (auto it = from; it != to; ++it) {
      if (it->contains("world")) w = it->at("world");
    }
    return w;
  };
  const json english = last_world(recs.begin(), lang), spanish = last_world(lang, recs.end());
  REQUIRE(english.is_object());
  REQUIRE(spanish.is_object());
  for (const json* w : {&english, &spanish}) {
    check_at(*w, "box1", 4.0, 1.0);   // the blue box: 1 m east, then 1 m south
    check_at(*w, "box2", -3.0, 3.0);  // the green box never moved
    check_at(*w, "box3", 2.0, -3.0);  // nor did the big red box
    check_at(*w, "box4", -3.0, 1.2);  // the small red box: south, then north again
    check_at(*w, "robot2", -5.0, -5.0, 1e-6);
    // robot1 went to the small red box after "the small one".
    const json& robot = object_in(*w, "robot1");
    CHECK(std::hypot(robot.at("x").get<double>() + 3.0, robot.at("y").get<double>() - 1.2) < 0.8);
  }
  // The push east: exactly 1 m, the robot's reply says so.
  for (const json& j : recs) {
    if (j.value("input", "") == "Robot1, push the blue box East!") {
      check_at(j.at("world"), "box1", 4.0, 2.0);
      CHECK(j.at("actions").back().at("action") == "push");
    }
  }
}

TEST_CASE("ecg chat: bad turns never end the session", "[dialog][cli]") {
  const Ran r = chat("",
                     "Robot1, fly to the blue box!\n"
                     "\n"
                     "blue the the box\n"
                     "Robot1, move to location 40 40!\n"
                     "Robot1, push the purple box North!\n"
                     ":frobnicate\n"
                     "where is the green box?\n");
  CHECK(r.status == 0);
  const std::vector<std::string> l = lines_of(r.out);
  REQUIRE(l.size() == 14);
  CHECK(l[1] == "robot1: Sorry, I don't know the word 'fly'.");
  CHECK(l[2] == "you: ");
  CHECK(l[3] == "robot1: Please say something.");
  CHECK(l[5] ==
        "robot1: Sorry, I understood only parts of that: I could not fit 'blue' and 'the' in "
        "with the rest.");
  CHECK(l[7].rfind("robot1: I can't move to (40.0, 40.0)", 0) == 0);
  CHECK(l[9] == "robot1: Sorry, I don't know what 'purple box' is.");
  CHECK(l[11] == "I don't know the command ':frobnicate'; :help lists the commands.");
  CHECK(l[13] == "robot1: The green box is at (-3.0, 3.0).");
}

TEST_CASE("ecg chat: bytes that are not text get a reply, in every output", "[dialog][cli]") {
  const fs::path page = temp("bad.html");
  const std::string input =
      "Robot1, move to \xff\xfe box\nRobot1,\x01 move\n:why\nwhere is box1?\n";
  const Ran r = chat("--json --html " + page.string(), input);
  CHECK(r.status == 0);
  const std::vector<json> recs = records(r.out);  // valid JSON: the bad bytes are replaced
  REQUIRE(recs.size() == 4);
  CHECK(recs[0].at("reply") ==
        "Sorry, I cannot read that: the input is not valid UTF-8 (at byte 16).");
  CHECK(recs[1].at("reply").get<std::string>().find("control character") != std::string::npos);
  CHECK(recs[3].at("reply") == "box1 is at (3.0, 2.0).");
  CHECK(slurp(page).find("box1 is at (3.0, 2.0).") != std::string::npos);
  fs::remove(page);
}

TEST_CASE("ecg chat --json: one record per line", "[dialog][cli]") {
  const Ran r =
      chat("--json", "# not a record\nRobot1, move to location 1 2!\n:undo\nwhere is box1?\n");
  REQUIRE(r.status == 0);
  const std::vector<json> recs = records(r.out);
  REQUIRE(recs.size() == 3);
  CHECK(recs[0].at("input") == "Robot1, move to location 1 2!");
  CHECK(recs[0].at("status") == "done");
  CHECK(recs[0].at("actions").at(0).at("action") == "move_to");
  CHECK(recs[0].at("ntuple").at("predicate_type") == "command");
  CHECK(recs[0].at("analysis").at("ok") == true);
  check_at(recs[0].at("world"), "robot1", 1.0, 2.0);
  CHECK(recs[1] == json{{"command", ":undo"},
                        {"output", "OK, the world is back as it was before the last command."}});
  CHECK(recs[2].at("status") == "answered");
  CHECK(recs[2].at("reply") == "box1 is at (3.0, 2.0).");
}

TEST_CASE("ecg chat: :save then --script gives the same transcript", "[dialog][cli]") {
  const fs::path saved = temp("saved.txt");
  const std::string dialog =
      "Robot1, move to the red box!\nthe small one\n:world\nwhere is the blue box?\n"
      "Robot1, push the blue box North!\n:undo\n:lang es\ndónde está la caja azul?\n";
  const Ran first = chat("", dialog + ":save " + saved.string() + "\n");
  REQUIRE(first.status == 0);
  const Ran again = chat("--script " + saved.string());
  REQUIRE(again.status == 0);
  // The replay prints the script's header comment first, and no ":save".
  std::vector<std::string> a = lines_of(first.out), b = lines_of(again.out);
  REQUIRE(a.size() >= 2);
  a.resize(a.size() - 2);
  REQUIRE_FALSE(b.empty());
  CHECK(b.front().rfind("# ecg chat script", 0) == 0);
  b.erase(b.begin());
  CHECK(a == b);
  fs::remove(saved);
}

TEST_CASE("ecg chat --svg and --html write the pictures and the page", "[dialog][cli]") {
  const fs::path dir = temp("pictures"), page = dir / "t.html";
  fs::remove_all(dir);
  const Ran r = chat("--svg " + dir.string() + " --html " + page.string(),
                     "Robot1, push the blue box East!\nwhere is the green box?\n");
  REQUIRE(r.status == 0);
  CHECK(fs::exists(dir / "scene-000.svg"));
  CHECK(fs::exists(dir / "turn-001.svg"));
  CHECK_FALSE(fs::exists(dir / "turn-002.svg"));
  CHECK(r.err.find("2 pictures in " + dir.string()) != std::string::npos);
  const std::string html = slurp(page);
  CHECK(html.find("where is the green box?") != std::string::npos);
  CHECK(html.find("The green box is at (-3.0, 3.0).") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("ecg chat --lang es says in Spanish what it wrote", "[dialog][cli]") {
  const fs::path dir = temp("imagenes"), page = dir / "t.html";
  fs::remove_all(dir);
  const Ran r = chat("--lang es --svg " + dir.string() + " --html " + page.string(),
                     "Robot1, empuja la caja azul al este!\n");
  REQUIRE(r.status == 0);
  CHECK(r.err.find("ecg chat: 2 imágenes en " + dir.string()) != std::string::npos);
  CHECK(r.err.find("la transcripción con los análisis está en " + page.string()) !=
        std::string::npos);
  CHECK(r.err.find("pictures") == std::string::npos);
  const std::string svg = slurp(dir / "scene-000.svg");  // the axes in the same words
  CHECK(svg.find("x (m), este →") != std::string::npos);
  CHECK(svg.find("y (m), norte ↑") != std::string::npos);
  // A page that cannot be written is said so in the same words.
  const Ran folder = chat("--lang es --html " + dir.string(), "");
  CHECK(folder.status == 2);
  CHECK(folder.err.find(dir.string() + " es una carpeta") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("ecg chat --lang es explains an analysis in Spanish", "[dialog][cli]") {
  const Ran r = chat("--lang es", "empuja la caja frobnica\n:why\n");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("palabra desconocida 'frobnica' en la posición 4") != std::string::npos);
  CHECK(r.out.find("(omitido: ") != std::string::npos);
  // (The n-tuple's `missing` keeps the analyzer's own message: it is data, not a reply.)
  CHECK(r.out.find("\n  unknown word") == std::string::npos);
  CHECK(r.out.find("left out") == std::string::npos);
}

TEST_CASE("ecg chat: unusable arguments are refused clearly", "[dialog][cli]") {
  Ran r = chat("-w /nonexistent/world.json");
  CHECK(r.status == 2);
  CHECK(r.err.find("/nonexistent/world.json") != std::string::npos);
  r = chat("--lang fr");
  CHECK(r.status == 2);
  CHECK(r.err.find("--lang must be en or es") != std::string::npos);
  r = chat("--script /nonexistent/script.txt");
  CHECK(r.status == 2);
  CHECK(r.err.find("cannot open the script") != std::string::npos);
  r = chat("hello");
  CHECK(r.status == 2);
  r = chat("--help");
  CHECK(r.status == 0);
  CHECK(r.out.find("--svg") != std::string::npos);
}

TEST_CASE("ecg chat, run, ntuple, eval and version refuse an unknown task with the known ones",
          "[dialog][cli]") {
  const fs::path exe = test_support::binary("ecg");
  for (const std::string& command :
       {std::string("chat"), std::string("run \"push it\""), std::string("ntuple \"push it\""),
        std::string("analyze \"push it\""), std::string("eval corpora/en-robot --db :memory:"),
        std::string("version")}) {
    INFO(command);
    const Ran r = test_support::run_line(exe, command + " --task chess", "");
    CHECK(r.status == 2);
    CHECK(r.err.find("unknown task 'chess' (known: robot, solitaire)") != std::string::npos);
  }
  // The default task, named: the same records as without --task.
  const Ran named = chat("--task robot --json", "Robot1, push the blue box East!\n");
  const Ran plain = chat("--json", "Robot1, push the blue box East!\n");
  REQUIRE(named.status == 0);
  CHECK(named.out == plain.out);
}

TEST_CASE("ecg version names the table a task's dialog would open", "[dialog][cli]") {
  const fs::path exe = test_support::binary("ecg");
  const Ran game = test_support::run_line(exe, "version --task solitaire --lang es", "");
  INFO(game.both());
  CHECK(game.status == 0);
  CHECK(game.out.rfind("ecg ", 0) == 0);
  CHECK(game.out.find("task solitaire, table ") != std::string::npos);
  CHECK(game.out.find("es-solitaire.ecgt: format ") != std::string::npos);
  const Ran missing = test_support::run_line(exe, "version -t /nonexistent.ecgt", "");
  CHECK(missing.status == 0);
  CHECK(missing.out.find("/nonexistent.ecgt: cannot be used (") != std::string::npos);
}
