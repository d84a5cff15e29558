// Moving a robot: goals from location descriptors, planned paths, driving them.
#include <algorithm>
#include <cmath>

#include "internal.hpp"
#include "planner.hpp"
#include "spatial.hpp"
#include "thresholds.hpp"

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

Phrase about(outcome::Kind k, const ObjectInfo& other) {
  Phrase p = phrase(k);
  p.other = named(other);
  return p;
}

// Why a robot cannot stand at p ("box1 is there"); nothing when it can.
std::optional<Phrase> why_not_here(const Scene& scene, const ObjectInfo& robot, Vec2 p) {
  const world::Room& room = scene.room;
  if (world::wall_clearance(room, p) < 0.0) return phrase(outcome::Kind::why_outside);
  const double radius = robot_radius(robot);
  if (world::wall_clearance(room, p) < radius) return phrase(outcome::Kind::why_near_wall);
  for (const ObjectInfo& o : scene.objects) {
    if (o.name == robot.name) continue;
    const double d = world::distance(o.footprint(), p);
    if (d == 0.0) return about(outcome::Kind::why_occupied, o);
    if (d < radius) return about(outcome::Kind::why_too_close, o);
  }
  return std::nullopt;
}

Phrase at_point(outcome::Kind k, Vec2 p) {
  Phrase said = phrase(k);
  said.position = p;
  return said;
}

GoalPose facing(Vec2 p, const ObjectInfo& landmark) {
  return {p, world::yaw_of(landmark.pose.position() - p)};
}

// Where the robot may stand for a relation to landmarks, best first.
std::vector<GoalPose> goal_poses(const LocationDescriptor& g, const std::vector<ObjectInfo>& marks,
                                 const ObjectInfo& robot) {
  const double gap = robot.size / 2 + th::kApproachGap;
  const Vec2 here = robot.pose.position();
  if (g.relation == Relation::location) return {{*point_of(g), std::nullopt}};
  if (g.relation == Relation::between) {
    return {{0.5 * (marks[0].pose.position() + marks[1].pose.position()), std::nullopt}};
  }
  // Nothing in the box world lies on or in anything: no place fits "onto box1".
  if (g.relation == Relation::on || g.relation == Relation::on_top_of || g.relation == Relation::in)
    return {};
  const ObjectInfo& l = marks.front();
  const Vec2 c = l.pose.position();
  std::vector<GoalPose> out;
  if (g.relation == Relation::away_from) {
    // "move away from box1": a metre further along the line from the landmark through the
    // robot.
    const Vec2 away = here - c;
    if (world::norm(away) > 0.0)
      out.push_back({here + (th::kDefaultMoveDistance / world::norm(away)) * away, std::nullopt});
    return out;
  }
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
    a.action = ActionKind::back_off;
    a.distance = -r.travelled;
    a.result =
        r.status == world::MotionStatus::reached ? ActionResult::reached : ActionResult::blocked;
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
  if (!path) return refused(at_point(outcome::Kind::no_path, goal));
  const std::vector<Vec2>& wp = path->waypoints;
  for (std::size_t k = 1; k < wp.size(); ++k) {
    const bool last = k + 1 == wp.size();
    const double heading =
        last ? yaw.value_or(world::yaw_of(wp[k] - wp[k - 1])) : world::yaw_of(wp[k + 1] - wp[k]);
    if (world::norm(wp[k] - wp[k - 1]) < 1e-6 && !last) continue;
    const world::MotionResult r = ctx.world.move_to(ctx.robot, {wp[k].x, wp[k].y, heading}, speed);
    if (r.status != world::MotionStatus::reached)
      return refused(at_point(outcome::Kind::got_stuck, goal));
  }
  if (wp.size() == 2 && world::norm(wp[1] - wp[0]) < 1e-6 && yaw) {
    ctx.world.turn_to(ctx.robot, *yaw);
  }
  Action a;
  a.robot = ctx.robot;
  a.action = ActionKind::move_to;
  a.path = wp;
  ctx.actions.push_back(a);
  return {};
}

namespace {

// "go back", "return to your starting point": to a place the world remembers for the robot.
Verdict move_back(const LocationDescriptor& goal, double speed, Context& ctx) {
  const bool to_start = goal.relation == Relation::start_point;
  const std::optional<world::Pose> there =
      to_start ? ctx.world.start_pose(ctx.robot) : ctx.world.pose_before_last_move(ctx.robot);
  if (!there)
    return refused(phrase(to_start ? outcome::Kind::no_start : outcome::Kind::not_moved_yet));
  const ObjectInfo robot = ctx.robot_info();
  const auto cannot = [&](Phrase why) {
    Phrase no = because_of(outcome::Kind::cannot_move_to, std::move(why));
    no.place = goal;
    return refused(std::move(no));
  };
  if (world::norm(there->position() - robot.pose.position()) > 1e-3) {
    if (auto why = why_not_here(ctx.scene(), robot, there->position()))
      return cannot(std::move(*why));
  }
  if (travel(ctx, there->position(), there->yaw, travel_speed(speed)).status != Status::done)
    return cannot(phrase(outcome::Kind::why_no_way_there));
  Phrase moved = phrase(outcome::Kind::moved_to);
  moved.place = goal;
  return done(std::move(moved));
}

}  // namespace

Verdict move_to_goal(const LocationDescriptor& goal, double speed, Context& ctx) {
  if (goal.relation == Relation::start_point || goal.relation == Relation::previous_place)
    return move_back(goal, speed, ctx);
  std::vector<ObjectInfo> marks;
  for (const ObjectDescriptor& d : goal.landmarks) {
    auto meant = objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    marks.push_back(std::get<std::vector<ObjectInfo>>(meant).front());
  }
  const Scene scene = ctx.scene();
  const ObjectInfo robot = ctx.robot_info();
  Phrase why = phrase(outcome::Kind::why_no_room);
  for (const GoalPose& g : goal_poses(goal, marks, robot)) {
    if (auto not_here = why_not_here(scene, robot, g.position)) {
      why = std::move(*not_here);
      continue;
    }
    const world::Snapshot snap = ctx.world.snapshot();
    const std::size_t done_before = ctx.actions.size();
    if (travel(ctx, g.position, g.yaw, travel_speed(speed)).status == Status::done) {
      Phrase moved = phrase(outcome::Kind::moved_to);
      moved.place = goal;
      return done(std::move(moved));
    }
    ctx.world.restore(snap);
    ctx.actions.resize(done_before);
    why = phrase(outcome::Kind::why_no_way_there);
  }
  Phrase no = because_of(outcome::Kind::cannot_move_to, std::move(why));
  no.place = goal;
  return refused(std::move(no));
}

Verdict move_by(Heading heading, double distance, double speed, Context& ctx) {
  const ObjectInfo robot = ctx.robot_info();
  const Vec2 direction = unit_vector(heading);
  const Vec2 goal = robot.pose.position() + distance * direction;
  const auto cannot = [&](Phrase why) {
    Phrase no = because_of(outcome::Kind::cannot_move_by, std::move(why));
    no.distance = distance;
    no.heading = heading;
    return refused(std::move(no));
  };
  if (auto why = why_not_here(ctx.scene(), robot, goal)) return cannot(std::move(*why));
  Verdict v = travel(ctx, goal, world::yaw_of(direction), travel_speed(speed));
  if (v.status != Status::done) return cannot(phrase(outcome::Kind::why_no_way));
  Phrase moved = phrase(outcome::Kind::moved_by);
  moved.distance = distance;
  moved.heading = heading;
  return done(std::move(moved));
}

}  // namespace construe::solver::detail
