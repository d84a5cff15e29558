// Commands on the default world, from hand-written n-tuples (tests/data/ntuples):
// where things end up, what the reply says, and that refusals leave the world as it was.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "construe/solver/solver.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "test_reply_support.hpp"
#include "test_world_support.hpp"

using namespace construe;
using nlohmann::json;
using world::ObjectInfo;

namespace {

using construe::testing::default_world;

json ntuple(const std::string& name) {
  std::ifstream in(std::filesystem::path(CONSTRUE_SOURCE_DIR) / "tests/data/ntuples" /
                   (name + ".json"));
  REQUIRE(in);
  return json::parse(in);
}

struct Ran {
  solver::Outcome outcome;
  std::vector<ObjectInfo> before;
  std::vector<ObjectInfo> after;
};

Ran run(const std::string& name, std::uint64_t seed = 1) {
  world::SimWorld w = default_world();
  solver::Session session(seed);
  Ran r;
  r.before = w.objects();
  r.outcome = testing::worded(solver::solve(ntuple(name), testing::robot_units(), w, session));
  r.after = w.objects();
  CHECK(r.outcome.world.size() == r.after.size());
  return r;
}

const ObjectInfo& get(const std::vector<ObjectInfo>& objects, const std::string& name) {
  for (const ObjectInfo& o : objects) {
    if (o.name == name) return o;
  }
  FAIL("no object " << name);
  throw std::logic_error("unreachable");
}

world::Vec2 moved(const Ran& r, const std::string& name) {
  return get(r.after, name).pose.position() - get(r.before, name).pose.position();
}

// Every object but `moving` stayed within 1 mm of where it was.
void others_stayed(const Ran& r, const std::set<std::string>& moving) {
  for (const ObjectInfo& o : r.after) {
    if (moving.contains(o.name)) continue;
    INFO(o.name);
    CHECK(world::norm(moved(r, o.name)) < 1e-3);
  }
}

// Nothing changed at all: the world is exactly as it was.
void untouched(const Ran& r) {
  CHECK(r.outcome.actions.empty());
  for (std::size_t i = 0; i < r.after.size(); ++i) {
    INFO(r.after[i].name);
    CHECK(r.after[i].pose.x == r.before[i].pose.x);
    CHECK(r.after[i].pose.y == r.before[i].pose.y);
    CHECK(r.after[i].pose.yaw == r.before[i].pose.yaw);
  }
}

// A straight push of `box` by `distance` toward `dir`: on target, no drift, no spin.
void pushed_straight(const Ran& r, const std::string& box, world::Vec2 dir, double distance) {
  const world::Vec2 d = moved(r, box);
  const double along = world::dot(d, dir);
  CHECK(along > distance - 0.1);
  CHECK(along < distance + 0.1);
  CHECK(std::abs(world::cross(dir, d)) < 0.1);
  CHECK(std::abs(get(r.after, box).pose.yaw) < world::radians(10.0));
}

int count_actions(const solver::Outcome& o, solver::ActionKind kind) {
  int n = 0;
  for (const solver::Action& a : o.actions)
    n += a.action == kind ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("push the small red box 1 m south", "[solver][commands]") {
  const Ran r = run("push_small_red_box_south_1m");
  CHECK(r.outcome.status == solver::Status::done);
  CHECK(r.outcome.reply == "OK, I pushed the small red box 1.0 m south.");
  pushed_straight(r, "box4", {0, -1}, 1.0);
  others_stayed(r, {"box4", "robot1"});
  REQUIRE(count_actions(r.outcome, solver::ActionKind::push) == 1);
  CHECK(r.outcome.actions.back().object == "box4");
  CHECK(r.outcome.actions.back().heading == solver::Heading::south);
}

TEST_CASE("push the blue box east (the default distance)", "[solver][commands]") {
  const Ran r = run("push_blue_box_east");
  CHECK(r.outcome.status == solver::Status::done);
  pushed_straight(r, "box1", {1, 0}, 1.0);
  others_stayed(r, {"box1", "robot1"});
}

TEST_CASE("a push blocked by another box goes around it", "[solver][commands]") {
  const Ran r = run("push_box4_north_3m");
  CHECK(r.outcome.status == solver::Status::done);
  CHECK(r.outcome.reply == "OK, I pushed box4 3.0 m north, going around box2.");
  const ObjectInfo& box4 = get(r.after, "box4");
  CHECK(box4.pose.x == Approx(-3.0).margin(0.15));
  CHECK(box4.pose.y == Approx(4.2).margin(0.15));
  CHECK(std::abs(box4.pose.yaw) < world::radians(10.0));
  CHECK(count_actions(r.outcome, solver::ActionKind::push) >= 3);
  others_stayed(r, {"box4", "robot1"});
}

TEST_CASE("a push into a wall stops at the wall and says so", "[solver][commands]") {
  const Ran r = run("push_box4_west_5m");
  CHECK(r.outcome.status == solver::Status::done);
  CHECK(r.outcome.reply.find("stopped at the west wall") != std::string::npos);
  const ObjectInfo& box4 = get(r.after, "box4");
  CHECK(box4.pose.x - 0.25 == Approx(-6.0).margin(0.03));  // its west face at the wall
  CHECK(std::abs(box4.pose.y - 1.2) < 0.1);
  REQUIRE(count_actions(r.outcome, solver::ActionKind::push) == 1);
  CHECK(r.outcome.actions.back().result == solver::ActionResult::stopped_at_wall);
  CHECK(r.outcome.actions.back().moved == Approx(2.75).margin(0.05));
  others_stayed(r, {"box4", "robot1"});
}

TEST_CASE("a push with no room at its end is refused, nothing moves", "[solver][commands]") {
  const Ran r = run("push_box4_east_6m");
  CHECK(r.outcome.status == solver::Status::refused);
  CHECK(r.outcome.reply == "I can't push box4 6.0 m east: there is no room for it at (3.0, 1.2).");
  untouched(r);
}

TEST_CASE("push a box to a location", "[solver][commands]") {
  const Ran r = run("push_box4_to_location");
  CHECK(r.outcome.status == solver::Status::done);
  CHECK(get(r.after, "box4").pose.x == Approx(-1.0).margin(0.1));
  CHECK(get(r.after, "box4").pose.y == Approx(1.2).margin(0.1));
  others_stayed(r, {"box4", "robot1"});
}

TEST_CASE("push a box next to another", "[solver][commands]") {
  const Ran r = run("push_small_box_next_to_green_box");
  CHECK(r.outcome.status == solver::Status::done);
  const double g =
      world::distance(get(r.after, "box4").footprint(), get(r.after, "box2").footprint());
  CHECK(g > 0.1);
  CHECK(g < 0.4);
  others_stayed(r, {"box4", "robot1"});
}

TEST_CASE("pushing a robot or an unknown box is refused", "[solver][commands]") {
  const Ran robot = run("push_robot2");
  CHECK(robot.outcome.status == solver::Status::refused);
  CHECK(robot.outcome.reply == "I can't push robot2.");
  untouched(robot);
  const Ran unknown = run("push_small_green_box");
  CHECK(unknown.outcome.status == solver::Status::refused);
  CHECK(unknown.outcome.reply == "Sorry, I don't know what 'small green box' is.");
  untouched(unknown);
}

TEST_CASE("an indefinite box is picked with the session's seed", "[solver][commands]") {
  const Ran a = run("push_a_red_box_north", 5);
  const Ran b = run("push_a_red_box_north", 5);
  REQUIRE(a.outcome.status == solver::Status::done);
  REQUIRE(count_actions(a.outcome, solver::ActionKind::push) == 1);
  const std::string chosen = a.outcome.actions.back().object;
  CHECK((chosen == "box3" || chosen == "box4"));
  CHECK(b.outcome.actions.back().object == chosen);
  pushed_straight(a, chosen, {0, 1}, 0.5);
}

TEST_CASE("move to an object, a location, a side, behind, between", "[solver][commands]") {
  SECTION("to the green box") {
    const Ran r = run("move_to_green_box");
    CHECK(r.outcome.reply == "OK, I moved to the green box.");
    const ObjectInfo& robot = get(r.after, "robot1");
    const double g = world::distance(robot.footprint(), get(r.after, "box2").footprint());
    CHECK(g == Approx(0.15).margin(0.05));
    const double facing =
        world::yaw_of(get(r.after, "box2").pose.position() - robot.pose.position());
    CHECK(std::abs(world::wrap_angle(robot.pose.yaw - facing)) < world::radians(5.0));
    others_stayed(r, {"robot1"});
  }
  SECTION("to location 1 2") {
    const Ran r = run("move_to_location_1_2");
    CHECK(get(r.after, "robot1").pose.x == Approx(1.0).margin(0.03));
    CHECK(get(r.after, "robot1").pose.y == Approx(2.0).margin(0.03));
  }
  SECTION("2 m north") {
    const Ran r = run("move_north_2m");
    CHECK(r.outcome.reply == "OK, I moved 2.0 m north.");
    CHECK(get(r.after, "robot1").pose.x == Approx(0.0).margin(0.03));
    CHECK(get(r.after, "robot1").pose.y == Approx(2.0).margin(0.03));
  }
  SECTION("to the north side of the blue box") {
    const Ran r = run("move_north_side_of_blue_box");
    CHECK(get(r.after, "robot1").pose.x == Approx(3.0).margin(0.05));
    CHECK(get(r.after, "robot1").pose.y == Approx(2.0 + 0.5 + 0.25 + 0.15).margin(0.05));
    others_stayed(r, {"robot1"});
  }
  SECTION("behind box1 (the far side from the robot)") {
    const Ran r = run("move_behind_box1");
    const world::Vec2 box1 = get(r.after, "box1").pose.position();
    const world::Vec2 away = box1 - get(r.before, "robot1").pose.position();
    const world::Vec2 robot = get(r.after, "robot1").pose.position();
    CHECK(world::dot(robot - box1, away) > 0.0);
    CHECK(std::abs(world::cross(away, robot - box1)) / world::norm(away) < 0.1);  // on the line
    others_stayed(r, {"robot1"});
  }
  SECTION("between box1 and box3") {
    const Ran r = run("move_between_box1_and_box3");
    CHECK(get(r.after, "robot1").pose.x == Approx(2.5).margin(0.05));
    CHECK(get(r.after, "robot1").pose.y == Approx(-0.5).margin(0.05));
  }
}

TEST_CASE("unreachable goals are refused and the world is left as it was", "[solver][commands]") {
  const Ran outside = run("move_to_location_10_10");
  CHECK(outside.outcome.status == solver::Status::refused);
  CHECK(outside.outcome.reply == "I can't move to (10.0, 10.0): that is outside the room.");
  untouched(outside);
  const Ran taken = run("move_to_location_3_2");
  CHECK(taken.outcome.status == solver::Status::refused);
  CHECK(taken.outcome.reply == "I can't move to (3.0, 2.0): box1 is there.");
  untouched(taken);
}

TEST_CASE("serial processes run in order", "[solver][commands]") {
  const Ran r = run("serial_north_then_east");
  CHECK(r.outcome.reply == "OK, I moved 1.0 m north, then moved 1.0 m east.");
  CHECK(get(r.after, "robot1").pose.x == Approx(1.0).margin(0.03));
  CHECK(get(r.after, "robot1").pose.y == Approx(1.0).margin(0.03));
  const Ran push = run("serial_push_then_move");
  CHECK(push.outcome.status == solver::Status::done);
  pushed_straight(push, "box4", {0, -1}, 1.0);
  CHECK(world::norm(get(push.after, "robot1").pose.position()) < 0.03);
}

TEST_CASE("a sequence whose later step is refused undoes the earlier ones", "[solver][commands]") {
  const Ran r = run("serial_second_step_refused");
  CHECK(r.outcome.status == solver::Status::refused);
  untouched(r);
}

TEST_CASE("conditionals act or say why not", "[solver][commands]") {
  const Ran yes = run("conditional_red_push_south");
  CHECK(yes.outcome.status == solver::Status::done);
  CHECK(yes.outcome.reply == "The box near the green box is red, so I pushed it 1.0 m south.");
  pushed_straight(yes, "box4", {0, -1}, 1.0);
  others_stayed(yes, {"box4", "robot1"});
  const Ran no = run("conditional_blue_push_south");
  CHECK(no.outcome.status == solver::Status::answered);
  CHECK(no.outcome.reply ==
        "I did nothing, because the box near the green box is not blue (it is red).");
  untouched(no);
}

TEST_CASE("commands to robot2 and to several robots", "[solver][commands]") {
  const Ran two = run("robot2_move_north");
  CHECK(two.outcome.status == solver::Status::done);
  CHECK(get(two.after, "robot2").pose.y == Approx(-4.0).margin(0.03));
  others_stayed(two, {"robot2"});
  const Ran both = run("robots_move_east");
  CHECK(both.outcome.reply == "OK, robot1 moved 1.0 m east and robot2 moved 1.0 m east.");
  CHECK(get(both.after, "robot1").pose.x == Approx(1.0).margin(0.03));
  CHECK(get(both.after, "robot2").pose.x == Approx(-4.0).margin(0.03));
  const Ran all = run("all_robots_move_north");
  CHECK(get(all.after, "robot1").pose.y == Approx(1.0).margin(0.03));
  CHECK(get(all.after, "robot2").pose.y == Approx(-4.0).margin(0.03));
}

TEST_CASE("stop, not understood and unusable n-tuples", "[solver][commands]") {
  const Ran stop = run("stop");
  CHECK(stop.outcome.status == solver::Status::done);
  CHECK(stop.outcome.reply == "OK, I stopped.");
  const Ran nu = run("not_understood");
  CHECK(nu.outcome.status == solver::Status::error);
  CHECK(nu.outcome.reply.find("a process for frobnicate") != std::string::npos);
  const Ran bad = run("bad_heading");
  CHECK(bad.outcome.status == solver::Status::error);
  CHECK(bad.outcome.reply.find("/process/heading") != std::string::npos);
  untouched(bad);
  CHECK(run("move_nowhere").outcome.status == solver::Status::error);
}

TEST_CASE("the specializer's reason is worded by the reply file, its missing text is not said",
          "[solver][commands]") {
  struct Case {
    const char* reason;
    const char* english;
    const char* spanish;
  };
  const Case cases[] = {
      {"no_analysis", "Sorry, I did not understand that.", "Lo siento, no lo he entendido."},
      {"no_meaning", "Sorry, I found no meaning in that.",
       "Lo siento, no le encuentro ningún significado a eso."},
      {"no_template", "Sorry, I understood the words, but not what you want me to do.",
       "Lo siento, he entendido las palabras, pero no lo que quieres que haga."},
      {"required_field", "Sorry, I understood only part of what you want me to do.",
       "Lo siento, solo he entendido una parte de lo que quieres que haga."},
  };
  for (const Case& c : cases) {
    INFO(c.reason);
    json n = ntuple("not_understood");
    n["reason"] = c.reason;
    world::SimWorld w = default_world();
    solver::Session session(1);
    const solver::Outcome o = solver::solve(n, testing::robot_units(), w, session);
    CHECK(o.status == solver::Status::error);
    CHECK(testing::worded(o).reply == c.english);
    CHECK(testing::worded(o, testing::spanish()).reply == c.spanish);
  }
}

TEST_CASE("two identical solver runs give identical records", "[solver][commands]") {
  const Ran a = run("push_box4_north_3m");
  const Ran b = run("push_box4_north_3m");
  CHECK(solver::world_to_json(a.after) == solver::world_to_json(b.after));
  CHECK(solver::to_json(a.outcome) == solver::to_json(b.outcome));
}

TEST_CASE("a conditional step of a sequence acts only when its condition holds",
          "[solver][commands]") {
  auto with_box = [](const std::string& box) {
    std::string text = ntuple("serial_move_then_if_red_push").dump();
    for (std::size_t at; (at = text.find("BOX")) != std::string::npos;)
      text.replace(at, 3, box);
    return json::parse(text);
  };
  world::SimWorld red_world = default_world();
  solver::Session s1;
  const solver::Outcome red =
      testing::worded(solver::solve(with_box("box3"), testing::robot_units(), red_world, s1));
  CHECK(red.status == solver::Status::done);
  CHECK(red.reply == "OK, I moved to box3, then pushed box3 1.0 m north, since box3 is red.");
  CHECK(red_world.object("box3")->pose.y == Approx(-2.0).margin(0.1));
  world::SimWorld blue_world = default_world();
  solver::Session s2;
  const solver::Outcome blue =
      testing::worded(solver::solve(with_box("box1"), testing::robot_units(), blue_world, s2));
  CHECK(blue.status == solver::Status::done);
  CHECK(blue.reply ==
        "OK, I moved to box1, then did nothing more, because box1 is not red (it is blue).");
  CHECK(blue_world.object("box1")->pose.y == Approx(2.0).margin(0.01));
  json no_condition = with_box("box1");
  no_condition["process"]["processes"][1].erase("condition");
  CHECK(
      testing::worded(solver::solve(no_condition, testing::robot_units(), blue_world, s2)).status ==
      solver::Status::error);
}

TEST_CASE("the outcome names the objects singular descriptors were found to be",
          "[solver][commands]") {
  const Ran r = run("conditional_red_push_south");
  REQUIRE_FALSE(r.outcome.grounded.empty());
  bool condition_grounded = false;
  for (const solver::Grounding& g : r.outcome.grounded) {
    if (g.pointer == "/condition/protagonist") condition_grounded = g.object == "box4";
  }
  CHECK(condition_grounded);
}

TEST_CASE("a group of objects is pushed member by member", "[solver][commands]") {
  const Ran r = run("push_box1_and_box3_north");
  CHECK(r.outcome.status == solver::Status::done);
  CHECK(r.outcome.reply == "OK, I pushed box1 1.0 m north and pushed box3 1.0 m north.");
  pushed_straight(r, "box1", {0, 1}, 1.0);
  pushed_straight(r, "box3", {0, 1}, 1.0);
  // A member that fits nothing refuses the whole request before anything moves.
  json bad = ntuple("push_box1_and_box3_north");
  bad["process"]["acted_upon"][1]["referent"] = "box9";
  world::SimWorld w = default_world();
  solver::Session s;
  const std::vector<ObjectInfo> before = w.objects();
  const solver::Outcome o = testing::worded(solver::solve(bad, testing::robot_units(), w, s));
  CHECK(o.status == solver::Status::refused);
  CHECK(get(w.objects(), "box1").pose.y == get(before, "box1").pose.y);
  bad["process"]["acted_upon"] = json::array();
  CHECK(testing::worded(solver::solve(bad, testing::robot_units(), w, s)).status ==
        solver::Status::error);
}
