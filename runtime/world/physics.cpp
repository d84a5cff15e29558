#include "physics.hpp"

#include <algorithm>
#include <cmath>

namespace construe::world::physics {

namespace {

// Points along the square's boundary, corners included, at most `spacing` apart.
std::vector<Vec2> edge_samples(double side, double spacing) {
  const double h = side / 2.0;
  const auto n = static_cast<int>(std::max(1.0, std::ceil(side / spacing)));
  const Vec2 c[4] = {{h, -h}, {h, h}, {-h, h}, {-h, -h}};
  std::vector<Vec2> out;
  for (int e = 0; e < 4; ++e) {
    const Vec2 a = c[e];
    const Vec2 b = c[(e + 1) % 4];
    for (int k = 0; k < n; ++k)
      out.push_back(a + (static_cast<double>(k) / n) * (b - a));
  }
  return out;
}

// A 3 x 3 grid at the centres of the square's ninths: the floor's load spread evenly, so
// that sliding friction also resists spinning.
std::vector<Vec2> floor_samples(double side) {
  std::vector<Vec2> out;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      out.push_back({i * side / 3.0, j * side / 3.0});
  return out;
}

Vec2 clamp_norm(Vec2 v, double limit) {
  const double n = norm(v);
  return n > limit ? (limit / n) * v : v;
}

Vec2 position(const State& s) {
  return {s.x, s.y};
}

// Velocity of the material point at ground position p of a body.
Vec2 point_velocity(const State& s, Vec2 p) {
  const Vec2 r = p - position(s);
  return {s.vx - s.spin * r.y, s.vy + s.spin * r.x};
}

void apply(Load& load, const State& s, Vec2 p, Vec2 f) {
  load.fx += f.x;
  load.fy += f.y;
  load.torque += cross(p - position(s), f);
}

// Coulomb friction, made linear below the slip velocity so the equations stay smooth.
Vec2 friction(Vec2 slip, double normal_force, double mu, double slip_velocity) {
  const double speed = norm(slip);
  if (speed == 0.0) return {};
  return (-mu * normal_force / std::hypot(speed, slip_velocity)) * slip;
}

// Penalty force of a contact: depth along the outward normal n of what is hit, with
// damping on the approach speed, never pulling.
Vec2 contact_force(double depth, Vec2 n, Vec2 relative_velocity, const Physics& p) {
  const double vn = dot(relative_velocity, n);
  const double fn = std::max(0.0, p.contact_stiffness * depth - p.contact_damping * vn);
  const Vec2 tangential = relative_velocity - vn * n;
  return fn * n + friction(tangential, fn, p.contact_friction, p.slip_velocity);
}

void add_floor_friction(const Body& b, const State& s, const Physics& p, Load& load) {
  if (b.robot || (s.vx == 0.0 && s.vy == 0.0 && s.spin == 0.0)) return;
  const double normal = b.mass * p.gravity / static_cast<double>(b.floor_points.size());
  for (const Vec2 local : b.floor_points) {
    const Vec2 at = position(s) + rotate(local, s.yaw);
    apply(load, s, at, friction(point_velocity(s, at), normal, p.floor_friction, p.slip_velocity));
  }
}

// Forces where sample points of body a are inside the square of body b.
void add_penetration(const Body& a, const State& sa, Load& la, const Body& b, const State& sb,
                     Load& lb, const Physics& p) {
  for (const Vec2 local : a.edge_points) {
    const Vec2 at = position(sa) + rotate(local, sa.yaw);
    const Vec2 in_b = rotate(at - position(sb), -sb.yaw);
    const double dx = b.half - std::abs(in_b.x);
    const double dy = b.half - std::abs(in_b.y);
    if (dx <= 0.0 || dy <= 0.0) continue;
    // Out through the nearer face of b.
    const Vec2 n_local =
        dx < dy ? Vec2{in_b.x >= 0 ? 1.0 : -1.0, 0.0} : Vec2{0.0, in_b.y >= 0 ? 1.0 : -1.0};
    const Vec2 n = rotate(n_local, sb.yaw);
    const Vec2 rel = point_velocity(sa, at) - point_velocity(sb, at);
    const Vec2 f = contact_force(std::min(dx, dy), n, rel, p);
    apply(la, sa, at, f);
    apply(lb, sb, at, -1.0 * f);
  }
}

void add_body_contact(const Body& a, const State& sa, Load& la, const Body& b, const State& sb,
                      Load& lb, const Physics& p) {
  const double reach = (a.half + b.half) * kSqrt2;
  if (norm(position(sa) - position(sb)) >= reach) return;
  add_penetration(a, sa, la, b, sb, lb, p);
  add_penetration(b, sb, lb, a, sa, la, p);
}

void add_walls(const Body& b, const State& s, const Room& room, const Physics& p, Load& load) {
  const double reach = b.half * kSqrt2;
  if (wall_clearance(room, position(s)) >= reach) return;
  for (const Vec2 local : b.edge_points) {
    const Vec2 at = position(s) + rotate(local, s.yaw);
    const Vec2 v = point_velocity(s, at);
    const std::pair<double, Vec2> walls[] = {{room.min_x - at.x, {1.0, 0.0}},
                                             {at.x - room.max_x, {-1.0, 0.0}},
                                             {room.min_y - at.y, {0.0, 1.0}},
                                             {at.y - room.max_y, {0.0, -1.0}}};
    for (const auto& [depth, n] : walls) {
      if (depth > 0.0) apply(load, s, at, contact_force(depth, n, v, p));
    }
  }
}

// A saturated velocity controller tracking a position/heading setpoint: the robot's wheels.
void add_drive(const Body& b, const State& s, const DriveCommand& c, const Physics& p, Load& load) {
  Vec2 wanted;
  double spin_limit = p.robot_max_turn_rate;
  if (c.mode == DriveMode::drive) {
    const Vec2 h = direction(c.heading);
    const Vec2 side{-h.y, h.x};
    const Vec2 rel = position(s) - c.anchor;
    const double speed = std::min(c.speed, p.robot_max_speed);
    const double along = std::clamp(kPositionGain * (c.distance - dot(rel, h)), -speed, speed);
    const double lateral =
        std::clamp(-kPositionGain * dot(rel, side), -kLateralSpeed, kLateralSpeed);
    wanted = along * h + lateral * side;
  } else {
    wanted = clamp_norm(kPositionGain * (c.anchor - position(s)), kHoldSpeed);
    if (c.mode == DriveMode::turn) spin_limit = std::min(c.speed, p.robot_max_turn_rate);
  }
  const Vec2 f =
      clamp_norm((b.mass * kVelocityGain) * (wanted - Vec2{s.vx, s.vy}), p.robot_max_force);
  const double spin_wanted =
      std::clamp(kHeadingGain * wrap_angle(c.heading - s.yaw), -spin_limit, spin_limit);
  const double torque = std::clamp(b.inertia * kSpinGain * (spin_wanted - s.spin),
                                   -p.robot_max_torque, p.robot_max_torque);
  load.fx += f.x;
  load.fy += f.y;
  load.torque += torque;
}

}  // namespace

Model make_model(const WorldSpec& spec) {
  Model m{spec.room, spec.physics, {}};
  for (const ObjectSpec& o : spec.objects) {
    Body b;
    b.half = o.size / 2.0;
    b.mass = o.mass;
    b.inertia = o.mass * o.size * o.size / 6.0;  // a uniform square plate
    b.robot = o.body == BodyKind::robot;
    b.edge_points = edge_samples(o.size, spec.physics.sample_spacing);
    b.floor_points = floor_samples(o.size);
    m.bodies.push_back(std::move(b));
  }
  return m;
}

void compute_loads(const Model& model, const std::vector<State>& states,
                   const std::vector<DriveCommand>& commands, std::vector<Load>& loads) {
  const std::size_t n = model.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    add_floor_friction(b, states[i], model.physics, loads[i]);
    add_walls(b, states[i], model.room, model.physics, loads[i]);
    if (b.robot) add_drive(b, states[i], commands[i], model.physics, loads[i]);
    for (std::size_t j = i + 1; j < n; ++j) {
      add_body_contact(b, states[i], loads[i], model.bodies[j], states[j], loads[j], model.physics);
    }
  }
}

}  // namespace construe::world::physics
