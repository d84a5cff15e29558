// Moving a robot: goals from location descriptors, planned paths, driving them.
#include <algorithm>
#include <cmath>

#include "internal.hpp"
#include "planner.hpp"
#include "spatial.hpp"
#include "thresholds.hpp"
#include "words.hpp"

namespace construe::solver::detail {

namespace {

namespace th = thresholds;
using world::Footprint;
using world::ObjectInfo;
using world::Vec2;

struct GoalPose {
  Vec2 position;
  std::optional<double> yaw;  // facing the landmark, or the way the robot came
};

// Why a robot cannot stand at p, in words ("box1 is there"); empty when it can.
std::string why_not_here(const Scene& scene, const ObjectInfo& robot, Vec2 p) {
  const world::Room& room = scene.room;
  if (world::wall_clearance(room, p) < 0.0) return "that is outside the room";
  const double radius = robot_radius(robot);
  if (world::wall_clearance(room, p) < radius) return "it is too close to the wall";
  for (const ObjectInfo& o : scene.objects) {
    if (o.name == robot.name) continue;
    const double d = world::distance(o.footprint(), p);
    if (d == 0.0) return o.name + " is there";
    if (d < radius) return "it is too close to " + o.name;
  }
  return "";
}

GoalPose facing(Vec2 p, const ObjectInfo& landmark) {
  return {p, world::yaw_of(landmark.pose.position() - p)};
}

// Where the robot may stand for a relation to landmarks, best first.
std::vector<GoalPose> goal_poses(const LocationDescriptor& g, const std::vector<ObjectInfo>& marks,
                                 const ObjectInfo& robot) {
  const double gap = robot.size / 2 + th::kApproachGap;
  const Vec2 here = robot.pose.position();
  if (g.relation == Relation::location) return {{*g.point, std::nullopt}};
  if (g.relation == Relation::between) {
    return {{0.5 * (marks[0].pose.position() + marks[1].pose.position()), std::nullopt}};
  }
  const ObjectInfo& l = marks.front();
  const Vec2 c = l.pose.position();
  std::vector<GoalPose> out;
  if (const auto axis = relation_axis(g.relation, c, here)) {
    out.push_back(facing(point_beside(l.footprint(), *axis, gap), l));
    return out;
  }
  // at, near, next to: the near side first, then the four sides, nearest first.
  if (world::norm(here - c) > 0.0)
    out.push_back(
        facing(point_beside(l.footprint(), (1.0 / world::norm(here - c)) * (here - c), gap), l));
  std::vector<GoalPose> sides;
  for (const Heading h : {Heading::north, Heading::east, Heading::south, Heading::west})
    sides.push_back(facing(point_beside(l.footprint(), unit_vector(h), gap), l));
  std::stable_sort(sides.begin(), sides.end(), [&](const GoalPose& a, const GoalPose& b) {
    return world::norm(a.position - here) < world::norm(b.position - here);
  });
  out.insert(out.end(), sides.begin(), sides.end());
  return out;
}

// Backs the robot away from whatever it touches so that the planner can start.
void back_off_if_needed(Context& ctx, const std::vector<Footprint>& obs) {
  const ObjectInfo robot = ctx.robot_info();
  const double radius = robot_radius(robot);
  const Vec2 start = robot.pose.position();
  if (robot_fits(ctx.world.room(), obs, start, radius)) return;
  const Vec2 back = -1.0 * world::direction(robot.pose.yaw);
  for (double d = th::kBackOffStep; d <= th::kBackOffLimit + 1e-9; d += th::kBackOffStep) {
    if (!robot_fits(ctx.world.room(), obs, start + d * back, radius)) continue;
    const world::MotionResult r = ctx.world.drive(ctx.robot, -d, travel_speed(th::kDefaultSpeed));
    Action a;
    a.robot = ctx.robot;
    a.action = "back_off";
    a.distance = -r.travelled;
    a.result = r.status == world::MotionStatus::reached ? "reached" : "blocked";
    ctx.actions.push_back(a);
    return;
  }
}

}  // namespace

double robot_radius(const ObjectInfo& robot) {
  return robot.size / 2 * world::kSqrt2 + th::kRobotClearance;
}

double travel_speed(double speed) {
  return th::kBaseTravelSpeed + th::kTravelSpeedPerUnit * speed;
}

double push_speed(double speed) {
  return std::min(th::kMaxPushSpeed, th::kPushSpeedFactor * travel_speed(speed));
}

std::vector<Footprint> obstacles(const Scene& scene, const std::vector<std::string>& skip) {
  std::vector<Footprint> out;
  for (const ObjectInfo& o : scene.objects) {
    if (std::find(skip.begin(), skip.end(), o.name) == skip.end()) out.push_back(o.footprint());
  }
  return out;
}

Vec2 point_beside(const Footprint& f, Vec2 dir, double gap) {
  // distance() grows along the ray once it leaves the square: bisect for `gap`.
  double lo = 0.0;
  double hi = f.side * world::kSqrt2 + gap + 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (world::distance(f, f.center + mid * dir) < gap ? lo : hi) = mid;
  }
  return f.center + hi * dir;
}

Verdict travel(Context& ctx, Vec2 goal, std::optional<double> yaw, double speed) {
  const Scene before = ctx.scene();
  const std::vector<Footprint> obs = obstacles(before, {ctx.robot});
  back_off_if_needed(ctx, obs);
  const ObjectInfo robot = ctx.robot_info();
  const Vec2 start = robot.pose.position();
  const auto path = plan_robot_path(ctx.world.room(), obs, start, goal, robot_radius(robot));
  if (!path) return refused("I can't find a way to " + format_point(goal) + ".");
  const std::vector<Vec2>& wp = path->waypoints;
  for (std::size_t k = 1; k < wp.size(); ++k) {
    const bool last = k + 1 == wp.size();
    const double heading =
        last ? yaw.value_or(world::yaw_of(wp[k] - wp[k - 1])) : world::yaw_of(wp[k + 1] - wp[k]);
    if (world::norm(wp[k] - wp[k - 1]) < 1e-6 && !last) continue;
    const world::MotionResult r = ctx.world.move_to(ctx.robot, {wp[k].x, wp[k].y, heading}, speed);
    if (r.status != world::MotionStatus::reached)
      return refused("I got stuck on my way to " + format_point(goal) + ".");
  }
  if (wp.size() == 2 && world::norm(wp[1] - wp[0]) < 1e-6 && yaw) {
    ctx.world.turn_to(ctx.robot, *yaw);
  }
  Action a;
  a.robot = ctx.robot;
  a.action = "move_to";
  a.path = wp;
  ctx.actions.push_back(a);
  return {};
}

Verdict move_to_goal(const LocationDescriptor& goal, double speed, Context& ctx) {
  std::vector<ObjectInfo> marks;
  for (const ObjectDescriptor& d : goal.landmarks) {
    auto meant = objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    marks.push_back(std::get<std::vector<ObjectInfo>>(meant).front());
  }
  const Scene scene = ctx.scene();
  const ObjectInfo robot = ctx.robot_info();
  const std::string where = goal_phrase(goal);
  std::string why = "there is no room";
  for (const GoalPose& g : goal_poses(goal, marks, robot)) {
    why = why_not_here(scene, robot, g.position);
    if (!why.empty()) continue;
    const world::Snapshot snap = ctx.world.snapshot();
    const std::size_t done = ctx.actions.size();
    if (travel(ctx, g.position, g.yaw, travel_speed(speed)).status == Status::done)
      return {Status::done, "moved " + where, {}, {}};
    ctx.world.restore(snap);
    ctx.actions.resize(done);
    why = "I can't find a way there";
  }
  return refused("I can't move " + where + ": " + why + ".");
}

Verdict move_by(Vec2 direction, const std::string& words, double distance, double speed,
                Context& ctx) {
  const ObjectInfo robot = ctx.robot_info();
  const Vec2 goal = robot.pose.position() + distance * direction;
  const std::string why = why_not_here(ctx.scene(), robot, goal);
  const std::string what = format_metres(distance) + " " + words;
  if (!why.empty()) return refused("I can't move " + what + ": " + why + ".");
  Verdict v = travel(ctx, goal, world::yaw_of(direction), travel_speed(speed));
  if (v.status != Status::done) return refused("I can't move " + what + ": I can't find a way.");
  return {Status::done, "moved " + what, {}, {}};
}

}  // namespace construe::solver::detail
