// What a world is made of, as plain data: the room, the physics parameters and the
// objects. A world file (docs/world.md) parses into a WorldSpec; the simulation is built
// from one. check_spec() is the one place the semantic rules live.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "construe/world/geometry.hpp"

namespace construe::world {

// How an object moves: boxes are pushed, robots drive.
enum class BodyKind { box, robot };

struct ObjectSpec {
  std::string name;   // unique: box1, robot2
  std::string type;   // an ontology type name: box, robot, crate, ...
  std::string color;  // a colour name, or empty
  BodyKind body = BodyKind::box;
  double size = 0.0;  // side of the square footprint, m
  double mass = 0.0;  // kg
  Pose pose;

  Footprint footprint() const { return {pose.position(), size, pose.yaw}; }
};

// Physics parameters; every one may be overridden in a world file's "physics" block.
struct Physics {
  double gravity = 9.81;             // m/s^2: the floor's normal load under each box
  double floor_friction = 0.4;       // Coulomb coefficient, box on floor
  double contact_friction = 0.3;     // Coulomb coefficient, body on body and body on wall
  double contact_stiffness = 2.0e4;  // N/m for each penetrating contact sample point
  double contact_damping = 100.0;    // N s/m for each penetrating contact sample point
  double slip_velocity = 0.02;       // m/s: below this, friction is regularised (linear)
  double sample_spacing = 0.1;       // m between contact sample points along an edge
  double robot_mass = 20.0;          // kg, for robots whose "mass" is not given
  double robot_max_force = 400.0;    // N the drive can exert
  double robot_max_torque = 120.0;   // N m the drive can exert about the vertical
  double robot_max_speed = 1.5;      // m/s: no drive command goes faster
  double robot_max_turn_rate = 2.0;  // rad/s
  double accuracy = 1.0e-3;          // relative accuracy of the variable-step integrator
};

struct WorldSpec {
  Room room;
  Physics physics;
  std::vector<ObjectSpec> objects;
};

// A semantic defect: where it is (a JSON pointer into the world file's shape, for
// example "/objects/2/size") and what is wrong.
struct SpecProblem {
  std::string pointer;
  std::string message;
};

// Limits a world must respect (untrusted input stays within what the simulation and the
// planner handle).
inline constexpr double kMinObjectSide = 0.05;  // m
inline constexpr double kMaxObjectSide = 5.0;   // m
inline constexpr double kMinMass = 0.1;         // kg
inline constexpr double kMaxMass = 1000.0;      // kg
inline constexpr double kMaxRoomExtent = 50.0;  // m, along x and along y
inline constexpr double kMinRoomExtent = 1.0;   // m
inline constexpr std::size_t kMaxObjects = 64;
inline constexpr std::size_t kMaxNameLength = 64;
inline constexpr double kOverlapTolerance = 1e-3;  // m: touching objects are fine

// The first problem found, if any.
std::optional<SpecProblem> check_spec(const WorldSpec& spec);

// Whether a name is usable as an object name, type name or colour ([A-Za-z0-9_-]+).
bool is_identifier(const std::string& s);

}  // namespace construe::world
