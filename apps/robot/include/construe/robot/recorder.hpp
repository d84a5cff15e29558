// Where things went during a turn: a Robot API that forwards to the real world and samples
// every object's position after each motion primitive, so that a picture can draw the
// robot's path and each pushed box's track as they happened (not as planned). The
// solver's own snapshots and restores (a plan tried and given up) are followed: a restore
// drops the samples taken after the restored moment.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "construe/world/world.hpp"

namespace construe::robot {

// Every object's pose at one moment, in the world's object order.
struct Sample {
  double time = 0.0;
  std::vector<world::Pose> poses;
};

// One object's way through a turn, start first; only objects that moved have one.
struct Track {
  std::string name;
  bool robot = false;
  std::vector<world::Pose> poses;
};

class RecordingWorld final : public world::RobotApi {
 public:
  explicit RecordingWorld(std::unique_ptr<world::RobotApi> inner);

  // Forgets the samples and takes the first one of a new turn.
  void begin_turn();
  const std::vector<Sample>& samples() const { return samples_; }
  // The tracks since begin_turn(): objects whose way is longer than `min_length` metres.
  std::vector<Track> tracks(double min_length = 0.02) const;
  world::RobotApi& inner() { return *inner_; }

  const world::Room& room() const override { return inner_->room(); }
  std::vector<world::ObjectInfo> objects() const override { return inner_->objects(); }
  std::optional<world::ObjectInfo> object(std::string_view name) const override;
  std::optional<world::Pose> pose(std::string_view name) const override;
  world::MotionResult move_to(std::string_view robot, world::Pose goal, double speed) override;
  world::MotionResult turn_to(std::string_view robot, double yaw) override;
  world::MotionResult drive(std::string_view robot, double distance, double speed) override;
  void step(double seconds) override;
  void settle() override;
  double time() const override { return inner_->time(); }
  world::Snapshot snapshot() const override { return inner_->snapshot(); }
  std::optional<world::Pose> start_pose(std::string_view robot) const override {
    return inner_->start_pose(robot);
  }
  std::optional<world::Pose> pose_before_last_move(std::string_view robot) const override {
    return inner_->pose_before_last_move(robot);
  }
  void restore(const world::Snapshot& snapshot) override;

 private:
  void sample();
  std::unique_ptr<world::RobotApi> inner_;
  std::vector<Sample> samples_;
};

}  // namespace construe::robot
