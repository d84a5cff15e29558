// The box world as an application of the dialog engine (apps/robot): a session over it gives
// the records `ecg run` printed before the engine reached the robot through the interface
// (tests/data/app/robot-en.jsonl), and a command, a question, a clarification and undo work
// through the interface's calls.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "construe/dialog/session.hpp"
#include "construe/eval/check.hpp"
#include "construe/robot/robot_app.hpp"
#include "construe/world/world_file.hpp"
#include "test_app_support.hpp"

using namespace construe;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<robot::RobotApplication> default_robot() {
  auto spec = world::load_world(fs::path(CONSTRUE_SOURCE_DIR) / "corpora/worlds/default.json");
  REQUIRE(spec);
  auto made = robot::RobotApplication::create(spec.value());
  REQUIRE(made);
  return std::move(made).value();
}

dialog::Session session_over(std::unique_ptr<app::Application> a) {
  auto s = dialog::Session::create(testing::english_table(), std::move(a));
  REQUIRE(s);
  return std::move(s).value();
}

double x_of(const robot::RobotApplication& r, const std::string& name) {
  auto o = r.world().object(name);
  REQUIRE(o);
  return o->pose.x;
}

}  // namespace

TEST_CASE("robot app: a dialog's records are the ones `ecg run` printed", "[app][robot]") {
  std::ifstream in(fs::path(CONSTRUE_SOURCE_DIR) / "tests/data/app/robot-en.jsonl");
  REQUIRE(in);
  dialog::Session s = session_over(default_robot());
  std::string line;
  int turns = 0;
  while (std::getline(in, line)) {
    const json expected = json::parse(line);
    const json got = s.say(expected.at("input").get<std::string>()).record();
    INFO(expected.at("input") << "\n got " << got.dump() << "\n expected " << expected.dump());
    CHECK(eval::json_close(got, expected));
    ++turns;
  }
  CHECK(turns == 6);
}

TEST_CASE("robot app: clarification, question and undo through the interface", "[app][robot]") {
  auto owned = default_robot();
  robot::RobotApplication& r = *owned;
  dialog::Session s = session_over(std::move(owned));
  CHECK(s.application().task() == "robot");

  const dialog::Turn ask = s.say("push the box east");
  REQUIRE(ask.outcome.status == app::Status::clarify);
  REQUIRE(ask.outcome.pending);
  CHECK(ask.outcome.pending->candidates ==
        std::vector<std::string>{"box1", "box2", "box3", "box4"});
  CHECK(ask.outcome.pending->pointer == "/process/acted_upon");
  CHECK(x_of(r, "box4") == Approx(-3.0).margin(0.01));

  const dialog::Turn done = s.say("the small one");
  REQUIRE(done.outcome.status == app::Status::done);
  CHECK(done.outcome.ntuple.at("process").at("acted_upon").at("referent") == "box4");
  CHECK(done.outcome.actor == "robot1");
  CHECK(r.speaker(done.outcome, done.outcome.ntuple) == "robot1");
  CHECK(x_of(r, "box4") == Approx(-2.0).margin(0.05));
  CHECK(r.state_json().at("objects").size() == 6);

  // The pronoun is the box the clarification settled on.
  const dialog::Turn where = s.say("where is it?");
  REQUIRE(where.outcome.status == app::Status::answered);
  CHECK(where.outcome.answer.at("objects").at(0).at("name") == "box4");

  // Undo goes back over the one turn that changed the world, and no further.
  CHECK(s.undo());
  CHECK(x_of(r, "box4") == Approx(-3.0).margin(0.01));
  CHECK_FALSE(s.undo());
}

TEST_CASE("robot app: snapshot and restore, and the views of its state", "[app][robot]") {
  auto r = default_robot();
  const app::Snapshot before = r->snapshot();
  REQUIRE(r->world().drive("robot1", 1.0, 0.5).status == world::MotionStatus::reached);
  CHECK(x_of(*r, "robot1") == Approx(1.0).margin(0.05));
  r->restore(before);
  CHECK(x_of(*r, "robot1") == Approx(0.0).margin(0.01));
  // A snapshot of another task's state is not the robot's: nothing changes.
  r->restore(app::Snapshot{std::string("not a world")});
  CHECK(x_of(*r, "robot1") == Approx(0.0).margin(0.01));

  const reply::Replies words = reply::load_replies(testing::english_table());
  CHECK(r->state_table(words).find("box4") != std::string::npos);
  CHECK(r->banner_lines(words).size() == 6);
  const std::string svg = r->picture(words, {"a title", "a caption"});
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("a caption") != std::string::npos);
}
