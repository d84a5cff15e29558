// Path planning: robot paths around obstacles, push legs around obstacles.
#include <catch2/catch.hpp>

#include "planner.hpp"
#include "thresholds.hpp"

using namespace construe::solver;
using construe::world::Footprint;
using construe::world::Room;
using construe::world::Vec2;

namespace {

// Every segment of the path keeps (almost) `radius` from every obstacle.
void check_clear(const RobotPath& p, const std::vector<Footprint>& obs, double radius) {
  for (std::size_t i = 1; i < p.waypoints.size(); ++i) {
    for (const Footprint& f : obs) {
      CHECK(construe::world::distance(f, p.waypoints[i - 1], p.waypoints[i]) > radius - 0.01);
    }
  }
}

}  // namespace

TEST_CASE("a free straight line is the path", "[solver][planner]") {
  const auto p = plan_robot_path(Room{}, {}, {0, 0}, {2, 1}, 0.38);
  REQUIRE(p);
  CHECK(p->waypoints.size() == 2);
  CHECK(p->length == Approx(std::sqrt(5.0)));
}

TEST_CASE("a path goes around an obstacle and keeps its distance", "[solver][planner]") {
  const std::vector<Footprint> obs{{{1, 0}, 1.0, 0.0}};
  const auto p = plan_robot_path(Room{}, obs, {-1, 0}, {3, 0}, 0.38);
  REQUIRE(p);
  CHECK(p->waypoints.size() > 2);
  CHECK(p->length > 4.0);
  CHECK(p->length < 5.5);
  CHECK(p->waypoints.front() == Vec2{-1, 0});
  CHECK(p->waypoints.back() == Vec2{3, 0});
  check_clear(*p, obs, 0.38);
}

TEST_CASE("no path out of an enclosure, none into an obstacle", "[solver][planner]") {
  std::vector<Footprint> ring;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      if (dx != 0 || dy != 0) ring.push_back({{1.0 * dx, 1.0 * dy}, 1.0, 0.0});
  CHECK_FALSE(plan_robot_path(Room{}, ring, {0, 0}, {4, 4}, 0.38));
  CHECK_FALSE(plan_robot_path(Room{}, {{{2, 2}, 1.0, 0.0}}, {0, 0}, {2, 2}, 0.38));
  CHECK_FALSE(plan_robot_path(Room{}, {}, {0, 0}, {5.9, 0}, 0.38));  // against the wall
}

TEST_CASE("a push with a free line is one leg", "[solver][planner]") {
  const BoxPathRequest r{Room{}, {}, {{0, 0}, 0.5, 0.0}, {0, -2}, 0.25, 0.38};
  const auto legs = plan_box_path(r);
  REQUIRE(legs);
  REQUIRE(legs->size() == 1);
  CHECK((*legs)[0].heading == Heading::south);
  CHECK((*legs)[0].box_end.y == Approx(-2.0).margin(1e-9));
}

TEST_CASE("a blocked push goes around in legs that are each free", "[solver][planner]") {
  const std::vector<Footprint> obs{{{0, 1.8}, 1.0, 0.0}};
  const Footprint box{{0, 0}, 0.5, 0.0};
  const Vec2 goal{0, 3.0};
  const auto legs = plan_box_path({Room{}, obs, box, goal, 0.25, 0.38});
  REQUIRE(legs);
  CHECK(legs->size() >= 3);
  Footprint at = box;
  for (const PushLeg& leg : *legs) {
    CHECK(sweep_clear(Room{}, obs, at, leg.box_end));
    at.center = leg.box_end;
  }
  CHECK(at.center.x == Approx(goal.x).margin(1e-9));
  CHECK(at.center.y == Approx(goal.y).margin(1e-9));
}

TEST_CASE("a push leg needs room for the robot behind the box", "[solver][planner]") {
  // Against the west wall the robot fits neither west, north nor south of the box (its
  // turning circle needs 0.38 m from the wall): it can only push the box into the wall.
  const Room room{};
  const Footprint box{{room.min_x + 0.3, 0}, 0.5, 0.0};
  CHECK_FALSE(plan_box_path({room, {}, box, {room.min_x + 2.3, 0}, 0.25, 0.38}));
  // With room on its west side, the same push is one leg east.
  const Footprint free_box{{room.min_x + 1.2, 0}, 0.5, 0.0};
  const auto legs = plan_box_path({room, {}, free_box, {room.min_x + 3.2, 0}, 0.25, 0.38});
  REQUIRE(legs);
  REQUIRE(legs->size() == 1);
  CHECK((*legs)[0].heading == Heading::east);
  // A goal inside an obstacle has no plan.
  CHECK_FALSE(plan_box_path({room, {{{0, 0}, 1.0, 0.0}}, {{-3, 0}, 0.5, 0.0}, {0, 0}, 0.25, 0.38}));
}
