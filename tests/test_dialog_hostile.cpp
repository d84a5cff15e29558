// Hostile use of the dialog: a sentence the analyzer cannot finish in time is answered with
// "I ran out of time" (the limit is in the record); `ecg chat --html FILE` / `--svg DIR`
// aimed at a folder or an unwritable place fail at once with the reason and leave no .tmp
// file; control characters in a script are never echoed raw to the terminal.
#include <catch2/catch.hpp>

#include "dialog/session.hpp"
#include "test_hostile_support.hpp"
#include "world/sim_world.hpp"
#include "world/world_file.hpp"

using namespace construe;
using hostile::fs::path;

namespace {

const path kWorld = path(CONSTRUE_SOURCE_DIR) / "tests/data/dialog/small-world.json";

hostile::Ran chat(std::vector<std::string> args, const std::string& script) {
  args.insert(args.begin(), {hostile::bin("ecg").string(), "chat", "-w", kWorld.string()});
  return hostile::run(args, script);
}

// Files left in a folder whose name ends with .tmp.
std::vector<std::string> leftovers(const path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : hostile::fs::directory_iterator(dir, ec)) {
    if (e.path().string().find(".tmp") != std::string::npos) out.push_back(e.path().string());
  }
  return out;
}

}  // namespace

TEST_CASE("a sentence cut short by the timeout is answered: I ran out of time",
          "[dialog][hostile]") {
  auto table = Table::open((path(CONSTRUE_BINARY_DIR) / "share/en-robot.ecgt").string());
  REQUIRE(table);
  auto spec = world::load_world(kWorld);
  REQUIRE(spec);
  auto sim = world::SimWorld::create(spec.value());
  REQUIRE(sim);
  dialog::Options options;
  options.analyzer.timeout_ms = 0;  // every search is over before it starts
  auto session = dialog::Session::create(
      table.value(), std::make_unique<world::SimWorld>(std::move(sim).value()), options);
  REQUIRE(session);
  const dialog::Turn turn = session.value().say("Robot1, push the blue box East!");
  CHECK(turn.outcome.reply == "Sorry, I ran out of time on that sentence.");
  CHECK(turn.analysis.stopped_by == "timeout");
  CHECK(turn.record().at("analysis").at("stopped_by") == "timeout");
}

TEST_CASE("ecg chat --html into a folder fails with the reason and leaves no .tmp",
          "[dialog][hostile]") {
  const path dir = hostile::scratch("html_folder");
  const hostile::Ran r = chat({"--html", dir.string()}, "where is the green box?\n");
  CHECK(r.status == 2);
  CHECK(r.err == "ecg chat: " + dir.string() + " is a folder\n");
  CHECK(r.out.empty());
  CHECK(leftovers(dir).empty());
  CHECK(leftovers(dir.parent_path()).empty());
  hostile::fs::remove_all(dir);
}

TEST_CASE("ecg chat --html and --svg into unwritable places fail at once", "[dialog][hostile]") {
  // /proc refuses new files even to root, so this holds for every user.
  const hostile::Ran html = chat({"--html", "/proc/construe-transcript.html"}, "hello\n");
  CHECK(html.status == 2);
  CHECK(html.err.find("ecg chat: cannot write /proc/construe-transcript.html") == 0);
  const hostile::Ran svg = chat({"--svg", "/proc/self"}, "hello\n");
  CHECK(svg.status == 2);
  CHECK(svg.err.find("ecg chat: cannot write /proc/self/scene-000.svg") == 0);
  CHECK(svg.out.empty());
}

TEST_CASE("ecg chat shows control characters of a script as escapes", "[dialog][hostile]") {
  // ESC [2J clears a terminal, BEL rings it, ESC ]0; retitles it: none may reach it raw.
  const std::string line = "where is the \x1b[2Jgreen\x07 box\x1b]0;pwned\x07?\n";
  const hostile::Ran r = chat({}, line);
  CHECK(r.status == 0);
  CHECK(r.out.find('\x1b') == std::string::npos);
  CHECK(r.out.find('\x07') == std::string::npos);
  CHECK(r.out.find("you: where is the \\x1b[2Jgreen\\x07 box\\x1b]0;pwned\\x07?") !=
        std::string::npos);
}
