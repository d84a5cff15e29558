// The Robot API: the only way the solver touches a world. It names robots and objects by
// their names, moves robots with a few primitives and reports poses. The Simbody box world
// (sim_world.hpp) implements it; a real robot or another simulator could too. Nothing
// here includes Simbody.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/world/geometry.hpp"
#include "construe/world/spec.hpp"

namespace construe::world {

// An object as it is now: its properties and its current pose.
struct ObjectInfo {
  std::string name;
  std::string type;
  std::string color;
  BodyKind body = BodyKind::box;
  double size = 0.0;  // m
  double mass = 0.0;  // kg
  Pose pose;

  Footprint footprint() const { return {pose.position(), size, pose.yaw}; }
};

enum class MotionStatus {
  reached,     // the primitive finished where it was asked to
  blocked,     // the robot stopped making progress (a wall, a stuck box)
  timed_out,   // it took far longer than it should have
  not_a_robot  // the name is not a robot of this world
};

struct MotionResult {
  MotionStatus status = MotionStatus::reached;
  double travelled = 0.0;  // m along the drive direction (rad for turns)
  double seconds = 0.0;    // simulated time the primitive took
};

// The dynamic state of every body, in the world's object order, so that a plan that
// fails half-way can leave the world exactly as it was.
struct BodyState {
  Pose pose;
  double vx = 0.0;
  double vy = 0.0;
  double spin = 0.0;  // rad/s
};

struct NamedPose {
  std::string name;
  Pose pose;
};

struct Snapshot {
  double time = 0.0;
  std::vector<BodyState> bodies;
  // What a world that remembers moves (RobotApi::pose_before_last_move) knew then: where each
  // robot stood before its last move, and which robots have moved since the last settle().
  std::vector<NamedPose> before_last_move;
  std::vector<std::string> moving;
};

// Motion speeds are in m/s (drive) and bounded by the world's limits.
class RobotApi {
 public:
  virtual ~RobotApi() = default;

  virtual const Room& room() const = 0;
  // Every object (robots included), in the world file's order.
  virtual std::vector<ObjectInfo> objects() const = 0;
  virtual std::optional<ObjectInfo> object(std::string_view name) const = 0;
  // The pose of an object or robot.
  virtual std::optional<Pose> pose(std::string_view name) const = 0;

  // Turns toward the goal's position, drives straight to it, then turns to its yaw.
  virtual MotionResult move_to(std::string_view robot, Pose goal, double speed) = 0;
  // Turns in place to a heading (radians).
  virtual MotionResult turn_to(std::string_view robot, double yaw) = 0;
  // Drives straight along the current heading; a negative distance backs up.
  virtual MotionResult drive(std::string_view robot, double distance, double speed) = 0;

  // Lets time pass with every robot holding still.
  virtual void step(double seconds) = 0;
  // Lets time pass until nothing moves (or a few seconds have passed).
  virtual void settle() = 0;
  // Simulated seconds since the world was created.
  virtual double time() const = 0;

  virtual Snapshot snapshot() const = 0;
  virtual void restore(const Snapshot& snapshot) = 0;

  // Where a robot stood when the world was made, and where it stood before its last move
  // (its motions between two settle()s: the solver settles after each command, so this is
  // its place before the last command that moved it). None for a name that is no robot, a
  // robot that has not moved, or a world that keeps no such record.
  virtual std::optional<Pose> start_pose(std::string_view) const { return std::nullopt; }
  virtual std::optional<Pose> pose_before_last_move(std::string_view) const { return std::nullopt; }
};

}  // namespace construe::world
