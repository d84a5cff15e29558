// The planar force model on its own: friction, contact, walls and the drive controller.
#include <catch2/catch.hpp>

#include "physics.hpp"

using namespace construe::world;
using namespace construe::world::physics;

namespace {

WorldSpec two_boxes(double second_x) {
  WorldSpec w;
  w.objects.push_back({"a", "box", "", BodyKind::box, 1.0, 10.0, {0, 0, 0}});
  w.objects.push_back({"b", "box", "", BodyKind::box, 1.0, 10.0, {second_x, 0, 0}});
  return w;
}

std::vector<Load> loads_for(const Model& m, const std::vector<State>& s,
                            const std::vector<DriveCommand>& c) {
  std::vector<Load> out(s.size());
  compute_loads(m, s, c, out);
  return out;
}

}  // namespace

TEST_CASE("boxes at rest and apart feel no force at all", "[world][physics]") {
  const Model m = make_model(two_boxes(3.0));
  const std::vector<State> s{{0, 0, 0, 0, 0, 0}, {3, 0, 0, 0, 0, 0}};
  for (const Load& l : loads_for(m, s, {{}, {}})) {
    CHECK(l.fx == 0.0);
    CHECK(l.fy == 0.0);
    CHECK(l.torque == 0.0);
  }
}

TEST_CASE("a sliding box gets Coulomb friction against its motion", "[world][physics]") {
  const Model m = make_model(two_boxes(3.0));
  const std::vector<State> s{{0, 0, 0, 1.0, 0, 0}, {3, 0, 0, 0, 0, 0}};
  const Load l = loads_for(m, s, {{}, {}})[0];
  const double coulomb = m.physics.floor_friction * 10.0 * m.physics.gravity;
  CHECK(l.fx < 0.0);
  CHECK(-l.fx == Approx(coulomb).epsilon(0.01));
  CHECK(l.fy == Approx(0.0).margin(1e-9));
  CHECK(l.torque == Approx(0.0).margin(1e-9));
  // Spinning in place is resisted too.
  const std::vector<State> spin{{0, 0, 0, 0, 0, 1.0}, {3, 0, 0, 0, 0, 0}};
  CHECK(loads_for(m, spin, {{}, {}})[0].torque < 0.0);
}

TEST_CASE("overlapping boxes push each other apart, equal and opposite", "[world][physics]") {
  const Model m = make_model(two_boxes(0.99));
  const std::vector<State> s{{0, 0, 0, 0, 0, 0}, {0.99, 0, 0, 0, 0, 0}};
  const auto l = loads_for(m, s, {{}, {}});
  CHECK(l[0].fx < 0.0);
  CHECK(l[1].fx > 0.0);
  CHECK(l[0].fx + l[1].fx == Approx(0.0).margin(1e-9));
  CHECK(l[0].fy + l[1].fy == Approx(0.0).margin(1e-9));
}

TEST_CASE("a body through a wall is pushed back in", "[world][physics]") {
  WorldSpec w;
  w.objects.push_back({"a", "box", "", BodyKind::box, 1.0, 10.0, {5.51, 0, 0}});
  const Model m = make_model(w);
  const auto l = loads_for(m, {{5.51, 0, 0, 0, 0, 0}}, {{}});
  CHECK(l[0].fx < 0.0);
}

TEST_CASE("the drive pushes along the heading and saturates", "[world][physics]") {
  WorldSpec w;
  w.objects.push_back({"r", "robot", "", BodyKind::robot, 0.5, 20.0, {0, 0, 0}});
  const Model m = make_model(w);
  DriveCommand go{DriveMode::drive, {0, 0}, kPi / 2, 2.0, 0.5};  // 2 m north
  const Load l = loads_for(m, {{0, 0, kPi / 2, 0, 0, 0}}, {go})[0];
  CHECK(l.fy > 0.0);
  CHECK(std::abs(l.fx) < 1e-9);
  CHECK(std::hypot(l.fx, l.fy) <= m.physics.robot_max_force + 1e-9);
  // At the target and at rest there is nothing left to do.
  const Load done = loads_for(m, {{0, 2.0, kPi / 2, 0, 0, 0}}, {go})[0];
  CHECK(done.fy == Approx(0.0).margin(1e-9));
  // A heading error makes a torque toward the heading.
  DriveCommand turn{DriveMode::turn, {0, 0}, kPi / 2, 0.0, 2.0};
  CHECK(loads_for(m, {{0, 0, 0, 0, 0, 0}}, {turn})[0].torque > 0.0);
}
