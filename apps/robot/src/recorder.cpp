#include "construe/robot/recorder.hpp"

namespace construe::robot {

namespace {

// Closer samples than this add nothing a picture could show.
constexpr double kSampleResolution = 0.01;  // m

}  // namespace

RecordingWorld::RecordingWorld(std::unique_ptr<world::RobotApi> inner) : inner_(std::move(inner)) {
  begin_turn();
}

void RecordingWorld::begin_turn() {
  samples_.clear();
  sample();
}

void RecordingWorld::sample() {
  Sample s;
  s.time = inner_->time();
  for (const world::ObjectInfo& o : inner_->objects())
    s.poses.push_back(o.pose);
  samples_.push_back(std::move(s));
}

std::optional<world::ObjectInfo> RecordingWorld::object(std::string_view name) const {
  return inner_->object(name);
}

std::optional<world::Pose> RecordingWorld::pose(std::string_view name) const {
  return inner_->pose(name);
}

world::MotionResult RecordingWorld::move_to(std::string_view robot, world::Pose goal,
                                            double speed) {
  world::MotionResult r = inner_->move_to(robot, goal, speed);
  sample();
  return r;
}

world::MotionResult RecordingWorld::turn_to(std::string_view robot, double yaw) {
  world::MotionResult r = inner_->turn_to(robot, yaw);
  sample();
  return r;
}

world::MotionResult RecordingWorld::drive(std::string_view robot, double distance, double speed) {
  world::MotionResult r = inner_->drive(robot, distance, speed);
  sample();
  return r;
}

void RecordingWorld::step(double seconds) {
  inner_->step(seconds);
  sample();
}

void RecordingWorld::settle() {
  inner_->settle();
  sample();
}

void RecordingWorld::restore(const world::Snapshot& snapshot) {
  inner_->restore(snapshot);
  // What happened after the restored moment did not happen. A restore to an earlier turn
  // (undo) leaves no sample: the restored state starts the record afresh.
  while (!samples_.empty() && samples_.back().time > snapshot.time)
    samples_.pop_back();
  sample();
}

std::vector<Track> RecordingWorld::tracks(double min_length) const {
  std::vector<Track> out;
  if (samples_.empty()) return out;
  const std::vector<world::ObjectInfo> objects = inner_->objects();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Track t{objects[i].name, objects[i].body == world::BodyKind::robot, {}};
    double length = 0.0;
    for (const Sample& s : samples_) {
      if (i >= s.poses.size()) continue;
      const world::Pose p = s.poses[i];
      if (!t.poses.empty()) {
        const double step = world::norm(p.position() - t.poses.back().position());
        if (step < kSampleResolution) continue;
        length += step;
      }
      t.poses.push_back(p);
    }
    if (length > min_length) out.push_back(std::move(t));
  }
  return out;
}

}  // namespace construe::robot
