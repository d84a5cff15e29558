// The only translation unit that includes Simbody (compiling it costs about 6 s and
// 350 MB), built into the world library that SimWorld loads on first use, so that programs
// which never simulate never load Simbody. Each box and robot is a Planar mobilizer (yaw,
// x, y) on Ground; one custom force element hands the states to physics::compute_loads and
// applies what it returns.
#include "simbody_world.hpp"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "physics.hpp"

namespace construe::world {

extern "C" {

CONSTRUE_WORLD_LIBRARY_EXPORT bool construe_world_library_has_ndebug() {
#ifdef NDEBUG
  return true;
#else
  return false;
#endif
}

CONSTRUE_WORLD_LIBRARY_EXPORT RobotApi* construe_world_library_create(const WorldSpec* spec) {
  return new SimbodyWorld(*spec);
}

}  // extern "C"

namespace {

// Primitives are checked for completion (and stalls) at this simulated interval.
constexpr double kControlTick = 0.05;        // s
constexpr double kPositionTolerance = 0.01;  // m: a drive has arrived
constexpr double kCreepTolerance = 0.03;     // m: close enough when it has stalled
constexpr double kStillSpeed = 0.02;         // m/s: arrived means nearly stopped
constexpr double kYawTolerance = 0.0087;     // rad (0.5 degrees): a turn has arrived
constexpr double kStillSpin = 0.05;          // rad/s
constexpr double kStallWindow = 1.0;         // s: progress is measured over this
constexpr double kStallProgress = 0.005;     // m (or rad) per window: less is a stall
constexpr double kSettleSpeed = 1e-3;        // m/s and rad/s: the world is at rest
constexpr double kSettleLimit = 5.0;         // s: settle() gives up after this

physics::State body_state(const SimTK::MobilizedBody::Planar& m, const SimTK::State& s) {
  const SimTK::Vec3& q = m.getQ(s);  // yaw, x, y
  const SimTK::Vec3& u = m.getU(s);  // spin, vx, vy (ground frame)
  return {q[1], q[2], q[0], u[1], u[2], u[0]};
}

// Remembers progress over the last kStallWindow seconds.
class StallWatch {
 public:
  // True when the progress made over the last window is below the threshold.
  bool stalled(double now, double progress) {
    samples_.emplace_back(now, progress);
    while (samples_.size() > 1 && now - samples_[1].first >= kStallWindow)
      samples_.pop_front();
    if (now - samples_.front().first < kStallWindow) return false;
    return progress - samples_.front().second < kStallProgress;
  }

 private:
  std::deque<std::pair<double, double>> samples_;
};

}  // namespace

struct SimbodyWorld::Impl {
  WorldSpec spec;
  physics::Model model;
  std::vector<physics::DriveCommand> commands;  // read by the force element
  // A command changed since the integrator last started or resumed: it must drop its
  // cached forces before it steps again (resume()). Deferred, because the next primitive
  // usually changes a command again.
  bool stale = false;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody::Planar> bodies;
  std::unique_ptr<SimTK::RungeKutta2Integrator> integrator;

  explicit Impl(const WorldSpec& s);
  const SimTK::State& state() const { return integrator->getState(); }
  physics::State body(std::size_t i) const { return body_state(bodies[i], state()); }
  std::optional<std::size_t> index_of(std::string_view name) const;
  std::optional<std::size_t> robot_index(std::string_view name) const;

  void restart(SimTK::State s);
  void resume();
  void command(std::size_t i, const physics::DriveCommand& c);
  void advance(double seconds);
  void hold(std::size_t i);
  void hold_all();
  MotionResult run_turn(std::size_t i, double yaw);
  MotionResult run_drive(std::size_t i, Vec2 anchor, double heading, double distance, double speed);
};

namespace {

class BoxWorldForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit BoxWorldForce(const SimbodyWorld::Impl* world) : world_(world) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const std::size_t n = world_->bodies.size();
    states_.resize(n);
    loads_.assign(n, physics::Load{});
    for (std::size_t i = 0; i < n; ++i)
      states_[i] = body_state(world_->bodies[i], s);
    physics::compute_loads(world_->model, states_, world_->commands, loads_);
    for (std::size_t i = 0; i < n; ++i) {
      const physics::Load& l = loads_[i];
      body_forces[world_->bodies[i].getMobilizedBodyIndex()] +=
          SimTK::SpatialVec(SimTK::Vec3(0, 0, l.torque), SimTK::Vec3(l.fx, l.fy, 0));
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimbodyWorld::Impl* world_;
  // Scratch space reused across calls (the simulation is single-threaded).
  mutable std::vector<physics::State> states_;
  mutable std::vector<physics::Load> loads_;
};

}  // namespace

SimbodyWorld::Impl::Impl(const WorldSpec& s) : spec(s), model(physics::make_model(s)) {
  for (const ObjectSpec& o : spec.objects) {
    const double h = o.size / 2.0;
    // A thin square plate: only the vertical moment of inertia matters in the plane.
    const SimTK::Body::Rigid rigid(
        SimTK::MassProperties(o.mass, SimTK::Vec3(0), SimTK::UnitInertia::brick(h, h, 0.01)));
    SimTK::MobilizedBody::Planar m(matter.Ground(), SimTK::Transform(), rigid, SimTK::Transform());
    m.setDefaultQ(SimTK::Vec3(o.pose.yaw, o.pose.x, o.pose.y));
    bodies.push_back(m);
    physics::DriveCommand hold;
    hold.anchor = o.pose.position();
    hold.heading = o.pose.yaw;
    commands.push_back(hold);
  }
  SimTK::Force::Custom(forces, new BoxWorldForce(this));  // Simbody owns the element
  SimTK::State initial = system.realizeTopology();
  // Second order, two force evaluations a step (Runge-Kutta-Merson, fourth order, takes
  // five): contact and the regularised friction of a slowly sliding box bound the step far
  // below what the accuracy asks, so fewer evaluations a step is what saves time. Results
  // agree with Runge-Kutta-Merson within a millimetre on every corpus item.
  integrator = std::make_unique<SimTK::RungeKutta2Integrator>(system);
  integrator->setAccuracy(spec.physics.accuracy);
  // Stop exactly at each tick, so a changed command takes effect at a real step.
  integrator->setAllowInterpolation(false);
  restart(initial);
}

std::optional<std::size_t> SimbodyWorld::Impl::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    if (spec.objects[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> SimbodyWorld::Impl::robot_index(std::string_view name) const {
  auto i = index_of(name);
  if (!i || spec.objects[*i].body != BodyKind::robot) return std::nullopt;
  return i;
}

// Starts the integrator afresh from `s` (a new world, a restored snapshot): nothing of its
// past survives, and no cached force either.
void SimbodyWorld::Impl::restart(SimTK::State s) {
  system.realize(s, SimTK::Stage::Position);
  s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  integrator->initialize(s);
  stale = false;
}

// Goes on after a command changed: the cached forces are dropped, the integrator keeps its
// step size, and its state is changed in place (copying a Simbody state, as initialize()
// does, costs as much as a few force evaluations).
void SimbodyWorld::Impl::resume() {
  SimTK::State& now = integrator->updAdvancedState();
  system.realize(now, SimTK::Stage::Position);
  now.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  integrator->reinitialize(SimTK::Stage::Dynamics, false);
  stale = false;
}

void SimbodyWorld::Impl::command(std::size_t i, const physics::DriveCommand& c) {
  commands[i] = c;
  stale = true;
}

void SimbodyWorld::Impl::advance(double seconds) {
  if (stale) resume();
  const double target = integrator->getTime() + seconds;
  while (integrator->getTime() < target - 1e-12) {
    const auto status = integrator->stepTo(target);
    if (status == SimTK::Integrator::EndOfSimulation) break;
  }
}

void SimbodyWorld::Impl::hold(std::size_t i) {
  const physics::State b = body(i);
  command(i, physics::DriveCommand{physics::DriveMode::hold, {b.x, b.y}, b.yaw, 0.0, 0.0});
}

// Every robot holds where it is, and the integrator drops its cached forces before its
// next step (also in a world without robots: a step or a settle always does).
void SimbodyWorld::Impl::hold_all() {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (model.bodies[i].robot) hold(i);
  }
  stale = true;
}

MotionResult SimbodyWorld::Impl::run_turn(std::size_t i, double yaw) {
  const physics::State start = body(i);
  command(i, physics::DriveCommand{physics::DriveMode::turn,
                                   {start.x, start.y},
                                   yaw,
                                   0.0,
                                   spec.physics.robot_max_turn_rate});
  const double t0 = integrator->getTime();
  const double amount = std::abs(wrap_angle(yaw - start.yaw));
  const double limit = 2.0 * amount / spec.physics.robot_max_turn_rate + 3.0;
  StallWatch watch;
  MotionResult result{MotionStatus::reached, 0.0, 0.0};
  while (true) {
    advance(kControlTick);
    const physics::State b = body(i);
    const double left = std::abs(wrap_angle(yaw - b.yaw));
    const double now = integrator->getTime() - t0;
    if (left < kYawTolerance && std::abs(b.spin) < kStillSpin) break;
    if (watch.stalled(now, amount - left)) {
      result.status = MotionStatus::blocked;
      break;
    }
    if (now > limit) {
      result.status = MotionStatus::timed_out;
      break;
    }
  }
  result.travelled = std::abs(wrap_angle(body(i).yaw - start.yaw));
  result.seconds = integrator->getTime() - t0;
  hold(i);
  return result;
}

MotionResult SimbodyWorld::Impl::run_drive(std::size_t i, Vec2 anchor, double heading,
                                           double distance, double speed) {
  const double v = std::clamp(speed, 0.01, spec.physics.robot_max_speed);
  command(i, physics::DriveCommand{physics::DriveMode::drive, anchor, heading, distance, v});
  const double t0 = integrator->getTime();
  const double limit = 2.0 * std::abs(distance) / v + 4.0;
  const double sense = distance >= 0.0 ? 1.0 : -1.0;
  const Vec2 h = direction(heading);
  StallWatch watch;
  MotionResult result{MotionStatus::reached, 0.0, 0.0};
  while (true) {
    advance(kControlTick);
    const physics::State b = body(i);
    const double along = dot(Vec2{b.x, b.y} - anchor, h);
    const double left = std::abs(distance - along);
    const double now = integrator->getTime() - t0;
    result.travelled = along;
    if (left < kPositionTolerance && std::hypot(b.vx, b.vy) < kStillSpeed) break;
    if (watch.stalled(now, sense * along)) {
      if (left >= kCreepTolerance) result.status = MotionStatus::blocked;
      break;
    }
    if (now > limit) {
      result.status = MotionStatus::timed_out;
      break;
    }
  }
  result.seconds = integrator->getTime() - t0;
  hold(i);
  return result;
}

SimbodyWorld::SimbodyWorld(const WorldSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
SimbodyWorld::~SimbodyWorld() = default;

const Room& SimbodyWorld::room() const {
  return impl_->spec.room;
}

std::vector<ObjectInfo> SimbodyWorld::objects() const {
  std::vector<ObjectInfo> out;
  for (std::size_t i = 0; i < impl_->spec.objects.size(); ++i) {
    const ObjectSpec& o = impl_->spec.objects[i];
    const physics::State b = impl_->body(i);
    out.push_back(
        {o.name, o.type, o.color, o.body, o.size, o.mass, Pose{b.x, b.y, wrap_angle(b.yaw)}});
  }
  return out;
}

std::optional<ObjectInfo> SimbodyWorld::object(std::string_view name) const {
  auto i = impl_->index_of(name);
  if (!i) return std::nullopt;
  return objects()[*i];
}

std::optional<Pose> SimbodyWorld::pose(std::string_view name) const {
  auto i = impl_->index_of(name);
  if (!i) return std::nullopt;
  const physics::State b = impl_->body(*i);
  return Pose{b.x, b.y, wrap_angle(b.yaw)};  // the coordinate itself winds on
}

MotionResult SimbodyWorld::move_to(std::string_view robot, Pose goal, double speed) {
  auto i = impl_->robot_index(robot);
  if (!i) return {MotionStatus::not_a_robot, 0.0, 0.0};
  MotionResult total{MotionStatus::reached, 0.0, 0.0};
  const physics::State start = impl_->body(*i);
  const Vec2 to_goal = goal.position() - Vec2{start.x, start.y};
  if (norm(to_goal) > kPositionTolerance) {
    const double heading = yaw_of(to_goal);
    const MotionResult turn = impl_->run_turn(*i, heading);
    total.seconds += turn.seconds;
    if (turn.status != MotionStatus::reached) return {turn.status, 0.0, total.seconds};
    // Drive the line from where the turn ended, so the robot arrives at the goal itself.
    const physics::State b = impl_->body(*i);
    const Vec2 from{b.x, b.y};
    const Vec2 rest = goal.position() - from;
    const MotionResult d = impl_->run_drive(*i, from, yaw_of(rest), norm(rest), speed);
    total.seconds += d.seconds;
    total.travelled = d.travelled;
    if (d.status != MotionStatus::reached) return {d.status, d.travelled, total.seconds};
  }
  const MotionResult turn = impl_->run_turn(*i, goal.yaw);
  total.seconds += turn.seconds;
  total.status = turn.status;
  return total;
}

MotionResult SimbodyWorld::turn_to(std::string_view robot, double yaw) {
  auto i = impl_->robot_index(robot);
  if (!i) return {MotionStatus::not_a_robot, 0.0, 0.0};
  return impl_->run_turn(*i, yaw);
}

MotionResult SimbodyWorld::drive(std::string_view robot, double distance, double speed) {
  auto i = impl_->robot_index(robot);
  if (!i) return {MotionStatus::not_a_robot, 0.0, 0.0};
  const physics::State b = impl_->body(*i);
  return impl_->run_drive(*i, {b.x, b.y}, b.yaw, distance, speed);
}

void SimbodyWorld::step(double seconds) {
  impl_->hold_all();
  impl_->advance(seconds);
}

void SimbodyWorld::settle() {
  impl_->hold_all();
  const double t0 = impl_->integrator->getTime();
  while (impl_->integrator->getTime() - t0 < kSettleLimit) {
    impl_->advance(kControlTick);
    bool still = true;
    for (std::size_t i = 0; i < impl_->bodies.size() && still; ++i) {
      const physics::State b = impl_->body(i);
      still = std::hypot(b.vx, b.vy) < kSettleSpeed && std::abs(b.spin) < kSettleSpeed;
    }
    if (still) break;
  }
}

double SimbodyWorld::time() const {
  return impl_->integrator->getTime();
}

Snapshot SimbodyWorld::snapshot() const {
  Snapshot s;
  s.time = time();
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    const physics::State b = impl_->body(i);
    s.bodies.push_back({Pose{b.x, b.y, b.yaw}, b.vx, b.vy, b.spin});
  }
  return s;
}

void SimbodyWorld::restore(const Snapshot& snapshot) {
  SimTK::State s = impl_->state();
  s.setTime(snapshot.time);
  for (std::size_t i = 0; i < impl_->bodies.size() && i < snapshot.bodies.size(); ++i) {
    const BodyState& b = snapshot.bodies[i];
    impl_->bodies[i].setQ(s, SimTK::Vec3(b.pose.yaw, b.pose.x, b.pose.y));
    impl_->bodies[i].setU(s, SimTK::Vec3(b.spin, b.vx, b.vy));
  }
  impl_->restart(s);
  impl_->hold_all();
}

}  // namespace construe::world
