// The simulated world through the Robot API: NDEBUG, driving, pushing, bumping, walls,
// determinism, snapshots, the places a robot goes back to.
#include <catch2/catch.hpp>
#include <filesystem>

#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "test_world_support.hpp"

using namespace construe::world;

namespace {

using construe::testing::default_world;

// robot1 drives around box2's east side to box4's north face, then pushes it south.
void push_box4_south(SimWorld& w, double distance) {
  REQUIRE(w.move_to("robot1", {-2.0, 2.0, 0.0}, 0.8).status == MotionStatus::reached);
  REQUIRE(w.move_to("robot1", {-3.0, 1.9, -kPi / 2}, 0.8).status == MotionStatus::reached);
  w.drive("robot1", distance + 0.2, 0.4);
  w.settle();
}

}  // namespace

TEST_CASE("the Simbody unit is compiled without NDEBUG", "[world][sim]") {
  // Debian's Simbody is built without NDEBUG; a unit with it crashes (docs/world.md, "Simbody
  // facts").
  CHECK_FALSE(simbody_unit_has_ndebug());
}

TEST_CASE("a robot drives to a pose", "[world][sim]") {
  SimWorld w = default_world();
  const MotionResult r = w.move_to("robot1", {1.0, -1.0, kPi}, 0.8);
  CHECK(r.status == MotionStatus::reached);
  const Pose p = *w.pose("robot1");
  CHECK(p.x == Approx(1.0).margin(0.02));
  CHECK(p.y == Approx(-1.0).margin(0.02));
  CHECK(std::abs(wrap_angle(p.yaw - kPi)) < radians(1.0));
  CHECK(w.time() > 1.0);
  CHECK(w.move_to("box1", {0, 0, 0}, 0.5).status == MotionStatus::not_a_robot);
  CHECK(w.drive("nobody", 1.0, 0.5).status == MotionStatus::not_a_robot);
}

TEST_CASE("a pushed box moves by contact and the others do not move", "[world][sim]") {
  SimWorld w = default_world();
  const auto before = w.objects();
  push_box4_south(w, 1.0);
  const auto after = w.objects();
  for (std::size_t i = 0; i < after.size(); ++i) {
    const ObjectInfo& a = before[i];
    const ObjectInfo& b = after[i];
    if (b.name == "box4") {
      CHECK(a.pose.y - b.pose.y == Approx(1.0).margin(0.05));
      CHECK(std::abs(a.pose.x - b.pose.x) < 0.02);
      CHECK(std::abs(b.pose.yaw) < radians(2.0));
    } else if (b.name != "robot1") {
      CHECK(a.pose.x == b.pose.x);  // not a hair: no force reaches them
      CHECK(a.pose.y == b.pose.y);
    }
  }
}

TEST_CASE("a box pushed into another box bumps it", "[world][sim]") {
  SimWorld w = default_world();
  // From box4's south side, push it 1.3 m north; 1.05 m of floor lies between it and box2,
  // so box2 is bumped about 0.25 m north.
  REQUIRE(w.move_to("robot1", {-3.0, 0.5, kPi / 2}, 0.8).status == MotionStatus::reached);
  w.drive("robot1", 1.5, 0.4);
  w.settle();
  const Pose box2 = *w.pose("box2");
  CHECK(box2.y == Approx(3.25).margin(0.07));
  CHECK(w.pose("box4")->y < box2.y - 0.7);  // still below it
}

TEST_CASE("driving into a wall stops with a stall", "[world][sim]") {
  SimWorld w = default_world();
  REQUIRE(w.turn_to("robot1", 0.0).status == MotionStatus::reached);
  const MotionResult r = w.drive("robot1", 10.0, 1.0);
  CHECK(r.status == MotionStatus::blocked);
  CHECK(w.pose("robot1")->x == Approx(6.0 - 0.25).margin(0.02));
  CHECK(r.travelled == Approx(5.75).margin(0.05));
}

TEST_CASE("two identical runs give identical positions", "[world][sim]") {
  SimWorld a = default_world();
  SimWorld b = default_world();
  push_box4_south(a, 1.0);
  push_box4_south(b, 1.0);
  const auto pa = a.objects();
  const auto pb = b.objects();
  REQUIRE(pa.size() == pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    CHECK(pa[i].pose.x == pb[i].pose.x);
    CHECK(pa[i].pose.y == pb[i].pose.y);
    CHECK(pa[i].pose.yaw == pb[i].pose.yaw);
  }
  CHECK(a.time() == b.time());
}

TEST_CASE("restoring a snapshot puts every body back exactly", "[world][sim]") {
  SimWorld w = default_world();
  w.move_to("robot1", {-1.0, 0.0, 0.0}, 0.8);
  const Snapshot s = w.snapshot();
  const auto before = w.objects();
  push_box4_south(w, 0.5);
  REQUIRE(w.pose("box4")->y < 1.0);
  w.restore(s);
  const auto after = w.objects();
  for (std::size_t i = 0; i < after.size(); ++i) {
    CHECK(after[i].pose.x == before[i].pose.x);
    CHECK(after[i].pose.y == before[i].pose.y);
    CHECK(after[i].pose.yaw == before[i].pose.yaw);
  }
  CHECK(w.time() == s.time);
  // And the world goes on from there: holding still keeps it still.
  w.step(1.0);
  CHECK(w.pose("robot1")->x == Approx(-1.0).margin(0.01));
}

TEST_CASE("a world is created only from a valid spec", "[world][sim]") {
  WorldSpec spec;
  spec.objects.push_back({"a", "box", "", BodyKind::box, -1.0, 1.0, {0, 0, 0}});
  auto w = SimWorld::create(spec);
  REQUIRE_FALSE(w.has_value());
  CHECK(w.error().pointer == "/objects/0/size");
}

TEST_CASE("the world remembers each robot's start and its place before its last move",
          "[world][sim]") {
  SimWorld w = default_world();
  REQUIRE(w.start_pose("robot2"));
  CHECK(w.start_pose("robot2")->x == Approx(-5.0));
  CHECK_FALSE(w.start_pose("box1"));               // not a robot
  CHECK_FALSE(w.pose_before_last_move("robot1"));  // it has not moved
  // One move: every motion between two settles.
  REQUIRE(w.move_to("robot1", {1.0, 0.0, 0.0}, 0.8).status == MotionStatus::reached);
  REQUIRE(w.move_to("robot1", {1.0, 1.0, 0.0}, 0.8).status == MotionStatus::reached);
  w.settle();
  REQUIRE(w.pose_before_last_move("robot1"));
  CHECK(w.pose_before_last_move("robot1")->x == Approx(0.0).margin(0.02));
  CHECK(w.pose_before_last_move("robot1")->y == Approx(0.0).margin(0.02));
  const Snapshot after_first = w.snapshot();
  REQUIRE(w.move_to("robot1", {2.0, 1.0, 0.0}, 0.8).status == MotionStatus::reached);
  w.settle();
  CHECK(w.pose_before_last_move("robot1")->x == Approx(1.0).margin(0.02));
  CHECK(w.pose_before_last_move("robot1")->y == Approx(1.0).margin(0.02));
  CHECK(w.start_pose("robot1")->x == Approx(0.0));  // the start stays
  // A restore puts the record back with the bodies.
  w.restore(after_first);
  CHECK(w.pose_before_last_move("robot1")->x == Approx(0.0).margin(0.02));
  CHECK_FALSE(w.pose_before_last_move("robot2"));
}
