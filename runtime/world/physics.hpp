// The planar force model of the box world, as plain arithmetic on body states: floor
// friction, body-body and body-wall penalty contact, and the robots' drive controllers.
// The Simbody force element (simbody_world.cpp) only feeds states in and loads out, so this
// compiles without Simbody and is tested on its own. (Read by the C++17 Simbody unit.)
#pragma once

#include <vector>

#include "construe/world/geometry.hpp"
#include "construe/world/spec.hpp"

namespace construe::world::physics {

// Position and velocity of one body in the floor plane (ground frame).
struct State {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  double spin = 0.0;
};

// Force in the plane and torque about the vertical through the body's centre.
struct Load {
  double fx = 0.0;
  double fy = 0.0;
  double torque = 0.0;
};

struct Body {
  double half = 0.0;  // half the side
  double mass = 0.0;
  double inertia = 0.0;            // about the vertical axis, kg m^2
  bool robot = false;              // robots ride on wheels: no floor friction
  std::vector<Vec2> edge_points;   // contact samples on the boundary, body frame
  std::vector<Vec2> floor_points;  // friction samples under the body, body frame
};

enum class DriveMode { hold, turn, drive };

// What a robot's controller is asked to do; constant while a primitive runs.
struct DriveCommand {
  DriveMode mode = DriveMode::hold;
  Vec2 anchor;            // hold/turn: where to stay; drive: where the drive line starts
  double heading = 0.0;   // the yaw to hold, turn to or drive along
  double distance = 0.0;  // drive: how far along the line (signed)
  double speed = 0.5;     // drive: m/s limit; turn: rad/s limit
};

struct Model {
  Room room;
  Physics physics;
  std::vector<Body> bodies;
};

// Controller gains of the robots' drive (1/s): position error -> velocity setpoint,
// velocity error -> acceleration.
inline constexpr double kPositionGain = 4.0;
inline constexpr double kVelocityGain = 40.0;
inline constexpr double kHeadingGain = 8.0;
inline constexpr double kSpinGain = 40.0;
inline constexpr double kHoldSpeed = 0.3;     // m/s: fastest correction while holding
inline constexpr double kLateralSpeed = 0.2;  // m/s: fastest sideways correction on a line

Model make_model(const WorldSpec& spec);

// Adds every force of the model for the given states to `loads` (one per body, in the
// same order as model.bodies); `commands` has one entry per body (ignored for boxes).
void compute_loads(const Model& model, const std::vector<State>& states,
                   const std::vector<DriveCommand>& commands, std::vector<Load>& loads);

}  // namespace construe::world::physics
