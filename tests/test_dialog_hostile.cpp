// Hostile use of the dialog: a sentence the analyzer cannot finish in time is answered with
// "I ran out of time" (the limit is in the record); `ecg chat --html FILE` / `--svg DIR`
// aimed at a folder or an unwritable place fail at once with the reason and leave no .tmp
// file; control characters in a script are never echoed raw to the terminal; the Graphviz
// call behind --html runs no shell, so a hostile TMPDIR runs nothing.
#include <catch2/catch.hpp>

#include <fstream>

#include "construe/dialog/session.hpp"
#include "construe/process/process.hpp"
#include "construe/robot/robot_app.hpp"
#include "construe/world/world_file.hpp"
#include "test_hostile_support.hpp"

using namespace construe;
using hostile::fs::path;

namespace {

const path kWorld = path(CONSTRUE_SOURCE_DIR) / "tests/data/dialog/small-world.json";

hostile::Ran chat(std::vector<std::string> args, const std::string& script) {
  args.insert(args.begin(), {hostile::binary("ecg").string(), "chat", "-w", kWorld.string()});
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
  auto robot = robot::RobotApplication::create(spec.value());
  REQUIRE(robot);
  dialog::Options options;
  options.analyzer.timeout_ms = 0;  // every search is over before it starts
  auto session = dialog::Session::create(table.value(), std::move(robot).value(), options);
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

TEST_CASE("the Graphviz call of ecg chat --html runs no shell, whatever TMPDIR holds",
          "[dialog][hostile]") {
  // A stand-in `dot` first in PATH (Graphviz need not be installed), and a TMPDIR whose name
  // is a shell command: the page was drawn by `popen("dot -Tsvg '$TMPDIR/...'")` before.
  const path dir = hostile::scratch("dot_injection");
  const path fake_bin = dir / "bin";
  const path tmp = dir / "tmp'$(touch injected)'";
  hostile::fs::create_directories(fake_bin);
  hostile::fs::create_directories(tmp);
  {
    std::ofstream dot(fake_bin / "dot");
    dot << "#!/bin/sh\ncat > /dev/null\n"
           "echo '<svg xmlns=\"http://www.w3.org/2000/svg\"><title>stand-in</title></svg>'\n";
  }
  hostile::fs::permissions(fake_bin / "dot", hostile::fs::perms::owner_all);
  const path page = dir / "page.html";
  construe::process::Options options;
  options.input = "where is the green box?\n";
  options.working_dir = dir;
  options.environment = {{"PATH", fake_bin.string() + ":/usr/bin:/bin"}, {"TMPDIR", tmp.string()}};
  auto ran = construe::process::run(
      {hostile::binary("ecg").string(), "chat", "-w", kWorld.string(), "--html", page.string()},
      options);
  REQUIRE(ran);
  INFO(ran.value().err);
  CHECK(ran.value().exit_code == 0);
  CHECK_FALSE(hostile::fs::exists(dir / "injected"));
  CHECK(hostile::slurp(page).find("<title>stand-in</title>") != std::string::npos);
  hostile::fs::remove_all(dir);
}
