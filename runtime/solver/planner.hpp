// Path planning on occupancy grids (Boost.Graph A*): robot paths around every object and
// wall, inflated by the robot's turning circle, and push paths for a box as legs along
// the compass directions, each started from the box's far side.
#pragma once

#include <optional>
#include <vector>

#include "construe/world/geometry.hpp"
#include "ntuple.hpp"

namespace construe::solver {

// Whether a robot whose turning circle has `radius` fits at p: inside the room and at least
// `radius` from every obstacle.
bool robot_fits(const world::Room& room, const std::vector<world::Footprint>& obstacles,
                world::Vec2 p, double radius);

struct RobotPath {
  std::vector<world::Vec2> waypoints;  // start first, goal last
  double length = 0.0;
};

// A shortest 4-connected grid path from start to goal, shortened to the fewest straight
// segments that keep `radius` from every obstacle. Empty when there is none.
std::optional<RobotPath> plan_robot_path(const world::Room& room,
                                         const std::vector<world::Footprint>& obstacles,
                                         world::Vec2 start, world::Vec2 goal, double radius);

// Where a robot of half side `robot_half` stands, facing `heading`, to push `box` that way.
world::Vec2 contact_point(const world::Footprint& box, Heading heading, double robot_half);

// Whether `box` at its place keeps thresholds::kBoxClearance from every obstacle and is
// inside the room.
bool box_fits(const world::Room& room, const std::vector<world::Footprint>& obstacles,
              const world::Footprint& box);
// Whether `box` can slide straight to `to` without coming closer than kBoxClearance to an
// obstacle. The first obstacle in the way is reported through `in_the_way`.
bool sweep_clear(const world::Room& room, const std::vector<world::Footprint>& obstacles,
                 const world::Footprint& box, world::Vec2 to, std::size_t* in_the_way = nullptr);

struct PushLeg {
  Heading heading;
  world::Vec2 box_end;  // where the box's centre is after this leg
};

struct BoxPathRequest {
  world::Room room;
  std::vector<world::Footprint> obstacles;  // everything but the box and the pushing robot
  world::Footprint box;
  world::Vec2 goal;  // the box's centre at the end
  double robot_half = 0.25;
  double robot_radius = 0.38;
};

// The cheapest sequence of compass-direction pushes (path length plus
// thresholds::kTurnPenalty per change of direction) that brings the box to the goal with
// room for the robot behind it at the start of each leg. Empty when there is none.
std::optional<std::vector<PushLeg>> plan_box_path(const BoxPathRequest& request);

}  // namespace construe::solver
