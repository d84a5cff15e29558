// Pushing a box: plan its legs, then for each leg drive to its far side and push.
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

// How a series of legs ended.
struct PushRun {
  bool finished = true;                     // every leg was pushed to its end
  std::optional<Heading> wall;              // the wall the box stopped at, if it did
  std::optional<ObjectInfo> stuck_against;  // the object the box got stuck against, if any
  std::optional<Verdict> failure;           // the robot could not get into place
};

// The wall a footprint touches, if any.
std::optional<Heading> touching_wall(const world::Room& room, const Footprint& f) {
  double least = th::kWallContact;
  std::optional<Heading> wall;
  for (const Vec2 c : world::corners(f)) {
    const std::pair<double, Heading> walls[] = {{c.x - room.min_x, Heading::west},
                                                {room.max_x - c.x, Heading::east},
                                                {c.y - room.min_y, Heading::south},
                                                {room.max_y - c.y, Heading::north}};
    for (const auto& [d, side] : walls) {
      if (d < least) {
        least = d;
        wall = side;
      }
    }
  }
  return wall;
}

std::optional<ObjectInfo> nearest_other(const Scene& scene, const ObjectInfo& box,
                                        const std::string& robot) {
  std::optional<ObjectInfo> best;
  double least = th::kWallContact;
  for (const ObjectInfo& o : scene.objects) {
    if (o.name == box.name || o.name == robot) continue;
    if (const double g = gap(o, box); g < least) {
      least = g;
      best = o;
    }
  }
  return best;
}

Phrase push_phrase(outcome::Kind k, const Mention& object) {
  Phrase p = phrase(k);
  p.object = object;
  return p;
}

PushRun push_legs(const std::string& box_name, const std::vector<PushLeg>& legs, double speed,
                  Context& ctx) {
  PushRun run;
  const ObjectInfo robot = ctx.robot_info();
  for (const PushLeg& leg : legs) {
    const ObjectInfo box = *ctx.world.object(box_name);
    const Vec2 dir = unit_vector(leg.heading);
    const Vec2 contact = contact_point(box.footprint(), leg.heading, robot.size / 2);
    Verdict v = travel(ctx, contact, yaw_of(leg.heading), travel_speed(speed));
    if (v.status != Status::done) {
      Phrase no = push_phrase(outcome::Kind::push_cannot_reach, named(box));
      no.heading = leg.heading;
      run.failure = refused(std::move(no));
      run.finished = false;
      return run;
    }
    const double along = world::dot(leg.box_end - box.pose.position(), dir);
    const world::MotionResult r =
        ctx.world.drive(ctx.robot, along + th::kPushStandoff, push_speed(speed));
    const ObjectInfo after = *ctx.world.object(box_name);
    Action a;
    a.robot = ctx.robot;
    a.action = ActionKind::push;
    a.object = box_name;
    a.heading = leg.heading;
    a.distance = along;
    a.moved = world::dot(after.pose.position() - box.pose.position(), dir);
    const bool short_of_goal = a.moved < along - th::kShortfall;
    if (r.status != world::MotionStatus::reached || short_of_goal) {
      run.finished = false;
      run.wall = touching_wall(ctx.world.room(), after.footprint());
      if (!run.wall) run.stuck_against = nearest_other(ctx.scene(), after, ctx.robot);
      a.result = run.wall ? ActionResult::stopped_at_wall : ActionResult::blocked;
      ctx.actions.push_back(a);
      return run;
    }
    ctx.actions.push_back(a);
  }
  return run;
}

// The clause for a finished or stopped push ("pushed box4 1.0 m south"): `finished` is
// what it says when the box went all the way.
Verdict push_clause(const PushRun& run, Phrase finished, Vec2 start, Heading first, Context& ctx,
                    const std::string& box_name) {
  if (run.failure) return *run.failure;
  const ObjectInfo after = *ctx.world.object(box_name);
  const double moved = world::norm(after.pose.position() - start);
  if (run.wall) {
    Phrase p = push_phrase(outcome::Kind::pushed_to_wall, *finished.object);
    p.heading = first;
    p.side = run.wall;
    p.distance = moved;
    return done(std::move(p));
  }
  if (!run.finished) {
    Phrase p = push_phrase(
        run.stuck_against ? outcome::Kind::pushed_stuck_on : outcome::Kind::pushed_stuck,
        *finished.object);
    p.distance = moved;
    if (run.stuck_against) p.other = named(*run.stuck_against);
    return done(std::move(p));
  }
  return done(std::move(finished));
}

Heading opposite(Heading h) {
  switch (h) {
    case Heading::north:
      return Heading::south;
    case Heading::south:
      return Heading::north;
    case Heading::east:
      return Heading::west;
    case Heading::west:
      return Heading::east;
  }
  return h;
}

// Whether the robot has room on the box's far side from `h`.
bool room_behind(const Scene& scene, const ObjectInfo& box, const ObjectInfo& robot, Heading h) {
  const Vec2 p = contact_point(box.footprint(), h, robot.size / 2);
  return robot_fits(scene.room, obstacles(scene, {box.name, robot.name}), p, robot_radius(robot));
}

}  // namespace

Verdict push_toward(const ObjectInfo& box, const Mention& mention, Heading h, double distance,
                    double speed, Context& ctx) {
  const Scene scene = ctx.scene();
  const ObjectInfo robot = ctx.robot_info();
  const Vec2 start = box.pose.position();
  const Vec2 target = start + distance * unit_vector(h);
  const Footprint at_target{target, box.size, box.pose.yaw};
  const std::vector<Footprint> obs = obstacles(scene, {box.name, robot.name});
  const auto refusal = [&](outcome::Kind k) {
    Phrase p = push_phrase(k, mention);
    p.heading = h;
    return p;
  };
  std::vector<PushLeg> legs;
  std::optional<ObjectInfo> around;
  std::size_t blocker = obs.size();
  if (world::wall_clearance(scene.room, at_target) < 0.0 ||
      sweep_clear(scene.room, obs, box.footprint(), target, &blocker)) {
    // Straight: free, or into a wall, where the world itself stops the box.
    if (!room_behind(scene, box, robot, h)) {
      Phrase no = refusal(outcome::Kind::push_no_room_behind);
      no.side = opposite(h);
      return refused(std::move(no));
    }
    legs.push_back({h, target});
  } else {
    if (!box_fits(scene.room, obs, at_target)) {
      Phrase no = refusal(outcome::Kind::push_no_room_at);
      no.distance = distance;
      no.position = target;
      return refused(std::move(no));
    }
    // Name what the straight push would hit (obstacles are the scene's objects in order,
    // without the box and the robot).
    std::vector<ObjectInfo> others;
    for (const ObjectInfo& o : scene.objects) {
      if (o.name != box.name && o.name != robot.name) others.push_back(o);
    }
    if (blocker < others.size()) around = others[blocker];
    const auto plan = plan_box_path(
        {scene.room, obs, box.footprint(), target, robot.size / 2, robot_radius(robot)});
    if (!plan) {
      if (!around) return refused(refusal(outcome::Kind::push_no_way));
      Phrase no = refusal(outcome::Kind::push_no_way_around);
      no.other = named(*around);
      return refused(std::move(no));
    }
    legs = *plan;
  }
  const PushRun run = push_legs(box.name, legs, speed, ctx);
  Phrase finished =
      push_phrase(around ? outcome::Kind::pushed_around : outcome::Kind::pushed_by, mention);
  finished.distance = distance;
  finished.heading = h;
  if (around) finished.other = named(*around);
  return push_clause(run, std::move(finished), start, h, ctx, box.name);
}

Verdict push_to_goal(const ObjectInfo& box, const Mention& mention, const LocationDescriptor& goal,
                     double speed, Context& ctx) {
  std::vector<ObjectInfo> marks;
  for (const ObjectDescriptor& d : goal.landmarks) {
    auto meant = objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    marks.push_back(std::get<std::vector<ObjectInfo>>(meant).front());
  }
  // A description can name the pushed object as its own goal ("the biggest blue box to
  // box1" where that box is box1): no push can bring it there.
  for (const ObjectInfo& mark : marks) {
    if (mark.name != box.name) continue;
    Phrase same = push_phrase(outcome::Kind::push_onto_itself, mention);
    same.place = goal;
    return refused(std::move(same));
  }
  const Scene scene = ctx.scene();
  const ObjectInfo robot = ctx.robot_info();
  const std::vector<Footprint> obs = obstacles(scene, {box.name, robot.name});
  const double gap = th::kBoxClearance + th::kApproachGap;
  // Candidate places for the box's centre, best first.
  std::vector<Vec2> targets;
  if (goal.relation == Relation::location) {
    targets.push_back(*point_of(goal));
  } else if (goal.relation == Relation::between) {
    targets.push_back(0.5 * (marks[0].pose.position() + marks[1].pose.position()));
  } else if (goal.relation == Relation::away_from) {
    // "push the box away from box1": a metre further along the line from the landmark
    // through the box, else along the compass axis nearest to that line.
    const Vec2 away = box.pose.position() - marks[0].pose.position();
    if (world::norm(away) > 0.0) {
      const Vec2 along = (1.0 / world::norm(away)) * away;
      targets.push_back(box.pose.position() + th::kDefaultPushDistance * along);
      Heading best = Heading::north;
      for (const Heading h : {Heading::north, Heading::east, Heading::south, Heading::west}) {
        const Vec2 u = unit_vector(h);
        const Vec2 b = unit_vector(best);
        if (u.x * along.x + u.y * along.y > b.x * along.x + b.y * along.y) best = h;
      }
      targets.push_back(box.pose.position() + th::kDefaultPushDistance * unit_vector(best));
    }
  } else if (goal.relation == Relation::on || goal.relation == Relation::on_top_of ||
             goal.relation == Relation::in) {
    // Nothing in the box world goes on or in anything: no target.
  } else if (const auto axis =
                 relation_axis(goal.relation, marks[0].pose.position(), robot.pose.position())) {
    targets.push_back(point_beside(marks[0].footprint(), *axis, gap + box.size / 2));
  } else {
    const Vec2 c = marks[0].pose.position();
    const Vec2 toward = box.pose.position() - c;
    if (world::norm(toward) > 0.0)
      targets.push_back(point_beside(marks[0].footprint(), (1.0 / world::norm(toward)) * toward,
                                     gap + box.size / 2));
    for (const Heading h : {Heading::north, Heading::east, Heading::south, Heading::west})
      targets.push_back(point_beside(marks[0].footprint(), unit_vector(h), gap + box.size / 2));
  }
  const auto to_goal = [&](outcome::Kind k) {
    Phrase p = push_phrase(k, mention);
    p.place = goal;
    return p;
  };
  for (const Vec2 target : targets) {
    // point_beside measured from the landmark's footprint to the box's centre; the box
    // reaches out by its own half side in the square's directions.
    if (!box_fits(scene.room, obs, {target, box.size, box.pose.yaw})) continue;
    const auto plan = plan_box_path(
        {scene.room, obs, box.footprint(), target, robot.size / 2, robot_radius(robot)});
    if (!plan) continue;
    if (plan->empty()) return done(to_goal(outcome::Kind::left_in_place));
    const PushRun run = push_legs(box.name, *plan, speed, ctx);
    return push_clause(run, to_goal(outcome::Kind::pushed_to), box.pose.position(),
                       plan->front().heading, ctx, box.name);
  }
  if (goal.relation == Relation::location &&
      world::wall_clearance(scene.room, *point_of(goal)) < 0.0)
    return refused(to_goal(outcome::Kind::push_goal_outside));
  return refused(to_goal(outcome::Kind::push_goal_no_room));
}

}  // namespace construe::solver::detail
