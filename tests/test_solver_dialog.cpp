// Clarification turns: a definite description that fits several objects is asked back,
// and the next fragment n-tuple completes the pending request.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "construe/solver/run_loop.hpp"
#include "construe/solver/solver.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "test_reply_support.hpp"
#include "test_world_support.hpp"

using namespace construe;
using nlohmann::json;

namespace {

using construe::testing::default_world;

json ntuple(const std::string& name) {
  std::ifstream in(std::filesystem::path(CONSTRUE_SOURCE_DIR) / "tests/data/ntuples" /
                   (name + ".json"));
  REQUIRE(in);
  return json::parse(in);
}

world::Pose pose(const world::SimWorld& w, const std::string& name) {
  return *w.pose(name);
}

// One dialog: a world, a session, and the turns said so far.
struct Dialog {
  world::SimWorld world = default_world();
  solver::Session session;
  solver::Outcome say(const std::string& name) {
    return testing::worded(solver::solve(ntuple(name), testing::robot_units(), world, session));
  }
};

}  // namespace

TEST_CASE("which red box? the small one", "[solver][dialog]") {
  Dialog d;
  const world::Pose box4 = pose(d.world, "box4");
  const solver::Outcome ask = d.say("push_red_box_south");
  CHECK(ask.status == solver::Status::clarify);
  CHECK(ask.reply == "Which red box do you mean: box3 or box4?");
  REQUIRE(ask.pending);
  CHECK(request::to_json(ask.pending->request) ==
        request::to_json(request::from_json(ntuple("push_red_box_south")).value()));
  CHECK(ask.pending->pointer == "/process/acted_upon");
  CHECK(ask.pending->candidates == std::vector<std::string>{"box3", "box4"});
  CHECK(ask.actions.empty());
  REQUIRE(d.session.pending);

  const solver::Outcome done = d.say("fragment_the_small_one");
  CHECK(done.status == solver::Status::done);
  CHECK(done.reply == "OK, I pushed box4 1.0 m south.");
  CHECK(done.ntuple["process"]["acted_upon"]["referent"] == "box4");
  CHECK(done.ntuple["process"]["acted_upon"]["size"] == "small");
  CHECK(done.ntuple["process"]["acted_upon"]["color"] == "red");
  CHECK(box4.y - pose(d.world, "box4").y == Approx(1.0).margin(0.1));
  CHECK_FALSE(d.session.pending);
}

TEST_CASE("which red box? box3", "[solver][dialog]") {
  Dialog d;
  REQUIRE(d.say("push_red_box_south").status == solver::Status::clarify);
  const solver::Outcome done = d.say("fragment_box3");
  CHECK(done.status == solver::Status::done);
  CHECK(pose(d.world, "box3").y == Approx(-4.0).margin(0.1));
  CHECK(pose(d.world, "box4").y == 1.2);
}

TEST_CASE("an answer that fits none of them asks again", "[solver][dialog]") {
  Dialog d;
  REQUIRE(d.say("push_red_box_south").status == solver::Status::clarify);
  const solver::Outcome again = d.say("fragment_the_green_one");
  CHECK(again.status == solver::Status::clarify);
  CHECK(again.reply == "None of them is the green box. Which red box do you mean: box3 or box4?");
  REQUIRE(again.pending);
  CHECK(again.pending->candidates == std::vector<std::string>{"box3", "box4"});
  const solver::Outcome robot = d.say("fragment_robot2");
  CHECK(robot.status == solver::Status::clarify);
  CHECK(robot.reply.rfind("That is not one of them.", 0) == 0);
  const solver::Outcome done = d.say("fragment_the_big_red_one");
  CHECK(done.status == solver::Status::done);
  CHECK(pose(d.world, "box3").y == Approx(-4.0).margin(0.1));
}

TEST_CASE("questions are completed the same way", "[solver][dialog]") {
  Dialog d;
  REQUIRE(d.say("where_red_box").status == solver::Status::clarify);
  const solver::Outcome where = d.say("fragment_the_big_one");
  CHECK(where.status == solver::Status::answered);
  CHECK(where.reply == "box3 is at (2.0, -3.0).");
  // An ambiguous landmark: "which boxes are near the red box?" "The small one."
  REQUIRE(d.say("which_boxes_near_red_box").pending->pointer ==
          "/query/predication/relation/object");
  const solver::Outcome which = d.say("fragment_the_small_one");
  CHECK(which.status == solver::Status::answered);
  CHECK(which.answer["objects"] == json::array({"box2"}));
  // Three-way: "where is the biggest box?" "The green one."
  REQUIRE(d.say("where_biggest_box").pending->candidates.size() == 3);
  CHECK(d.say("fragment_the_green_one").reply == "box2 is at (-3.0, 3.0).");
}

TEST_CASE("a new request drops the open question", "[solver][dialog]") {
  Dialog d;
  REQUIRE(d.say("push_red_box_south").status == solver::Status::clarify);
  CHECK(d.say("where_green_box").status == solver::Status::answered);
  const solver::Outcome late = d.say("fragment_the_small_one");
  CHECK(late.status == solver::Status::error);
  CHECK(late.reply == "There is no question of mine that 'small box' answers.");
  CHECK(pose(d.world, "box4").y == 1.2);
}

TEST_CASE("the run loop carries the clarification from one n-tuple to the next",
          "[solver][dialog]") {
  world::SimWorld w = default_world();
  solver::Session session;
  std::vector<json> records;
  solver::run_ntuples(
      {ntuple("push_red_box_south"), ntuple("fragment_the_small_one")}, testing::robot_units(), w,
      session, [&](solver::Outcome o) { records.push_back(solver::to_json(testing::worded(o))); });
  REQUIRE(records.size() == 2);
  CHECK(records[0]["status"] == "clarify");
  CHECK(records[0]["pending"]["pointer"] == "/process/acted_upon");
  CHECK(records[0]["pending"]["candidates"] == json::array({"box3", "box4"}));
  CHECK(records[1]["status"] == "done");
  CHECK(records[1]["actions"].back()["action"] == "push");
  CHECK(records[1]["actions"].back()["object"] == "box4");
}
