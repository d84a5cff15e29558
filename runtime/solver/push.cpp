// Pushing a box: plan its legs, then for each leg drive to its far side and push.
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

// How a series of legs ended.
struct PushRun {
  bool finished = true;       // every leg was pushed to its end
  std::string wall;           // the wall the box stopped at ("west"), if it did
  std::string stuck_against;  // the object the box got stuck against, if any
  Verdict failure;            // status != done: the robot could not get into place
};

// The wall a footprint touches, if any.
std::string touching_wall(const world::Room& room, const Footprint& f) {
  double least = th::kWallContact;
  std::string wall;
  for (const Vec2 c : world::corners(f)) {
    const std::pair<double, const char*> walls[] = {{c.x - room.min_x, "west"},
                                                    {room.max_x - c.x, "east"},
                                                    {c.y - room.min_y, "south"},
                                                    {room.max_y - c.y, "north"}};
    for (const auto& [d, name] : walls) {
      if (d < least) {
        least = d;
        wall = name;
      }
    }
  }
  return wall;
}

std::string nearest_other(const Scene& scene, const ObjectInfo& box, const std::string& robot) {
  std::string best;
  double least = th::kWallContact;
  for (const ObjectInfo& o : scene.objects) {
    if (o.name == box.name || o.name == robot) continue;
    if (const double g = gap(o, box); g < least) {
      least = g;
      best = o.name;
    }
  }
  return best;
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
      run.failure = refused("I can't get behind " + box_name + " to push it " +
                            std::string(to_string(leg.heading)) + ".");
      run.finished = false;
      return run;
    }
    const double along = world::dot(leg.box_end - box.pose.position(), dir);
    const world::MotionResult r =
        ctx.world.drive(ctx.robot, along + th::kPushStandoff, push_speed(speed));
    const ObjectInfo after = *ctx.world.object(box_name);
    Action a;
    a.robot = ctx.robot;
    a.action = "push";
    a.object = box_name;
    a.heading = std::string(to_string(leg.heading));
    a.distance = along;
    a.moved = world::dot(after.pose.position() - box.pose.position(), dir);
    const bool short_of_goal = a.moved < along - th::kShortfall;
    if (r.status != world::MotionStatus::reached || short_of_goal) {
      run.finished = false;
      run.wall = touching_wall(ctx.world.room(), after.footprint());
      if (run.wall.empty()) run.stuck_against = nearest_other(ctx.scene(), after, ctx.robot);
      a.result = !run.wall.empty() ? "stopped_at_wall" : "blocked";
      ctx.actions.push_back(a);
      return run;
    }
    ctx.actions.push_back(a);
  }
  return run;
}

// The clause for a finished or stopped push: "pushed box4 1.0 m south".
Verdict push_clause(const PushRun& run, const std::string& mention, const std::string& goal_words,
                    Vec2 start, Heading first, const std::string& around, Context& ctx,
                    const std::string& box_name) {
  if (!run.failure.reply.empty()) return run.failure;
  const ObjectInfo after = *ctx.world.object(box_name);
  const double moved = world::norm(after.pose.position() - start);
  if (!run.wall.empty()) {
    return {Status::done,
            "pushed " + mention + " " + std::string(to_string(first)) +
                " until it stopped at the " + run.wall + " wall, after " + format_metres(moved),
            {},
            {}};
  }
  if (!run.finished) {
    return {Status::done,
            "pushed " + mention + " " + format_metres(moved) + ", but it got stuck" +
                (run.stuck_against.empty() ? "" : " against " + run.stuck_against),
            {},
            {}};
  }
  return {
      Status::done,
      "pushed " + mention + " " + goal_words + (around.empty() ? "" : ", going around " + around),
      {},
      {}};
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

Verdict push_toward(const ObjectInfo& box, const std::string& mention, Heading h, double distance,
                    double speed, Context& ctx) {
  const Scene scene = ctx.scene();
  const ObjectInfo robot = ctx.robot_info();
  const Vec2 start = box.pose.position();
  const Vec2 target = start + distance * unit_vector(h);
  const Footprint at_target{target, box.size, box.pose.yaw};
  const std::vector<Footprint> obs = obstacles(scene, {box.name, robot.name});
  const std::string heading(to_string(h));
  std::vector<PushLeg> legs;
  std::string around;
  std::size_t blocker = obs.size();
  if (world::wall_clearance(scene.room, at_target) < 0.0 ||
      sweep_clear(scene.room, obs, box.footprint(), target, &blocker)) {
    // Straight: free, or into a wall, where the world itself stops the box.
    if (!room_behind(scene, box, robot, h))
      return refused("I can't push " + mention + " " + heading +
                     ": there is no room for me on its " + std::string(to_string(opposite(h))) +
                     " side.");
    legs.push_back({h, target});
  } else {
    if (!box_fits(scene.room, obs, at_target)) {
      return refused("I can't push " + mention + " " + format_metres(distance) + " " + heading +
                     ": there is no room for it at " + format_point(target) + ".");
    }
    // Name what the straight push would hit (obstacles are the scene's objects in order,
    // without the box and the robot).
    std::vector<std::string> names;
    for (const ObjectInfo& o : scene.objects) {
      if (o.name != box.name && o.name != robot.name) names.push_back(o.name);
    }
    if (blocker < names.size()) around = names[blocker];
    const auto plan = plan_box_path(
        {scene.room, obs, box.footprint(), target, robot.size / 2, robot_radius(robot)});
    if (!plan) {
      return refused("I can't push " + mention + " " + heading + ": I can't find a way around " +
                     (around.empty() ? "what is in the way" : around) + ".");
    }
    legs = *plan;
  }
  const PushRun run = push_legs(box.name, legs, speed, ctx);
  return push_clause(run, mention, format_metres(distance) + " " + heading, start, h, around, ctx,
                     box.name);
}

Verdict push_to_goal(const ObjectInfo& box, const std::string& mention,
                     const LocationDescriptor& goal, double speed, Context& ctx) {
  std::vector<ObjectInfo> marks;
  for (const ObjectDescriptor& d : goal.landmarks) {
    auto meant = objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    marks.push_back(std::get<std::vector<ObjectInfo>>(meant).front());
  }
  const Scene scene = ctx.scene();
  const ObjectInfo robot = ctx.robot_info();
  const std::vector<Footprint> obs = obstacles(scene, {box.name, robot.name});
  const double gap = th::kBoxClearance + th::kApproachGap;
  // Candidate places for the box's centre, best first.
  std::vector<Vec2> targets;
  if (goal.relation == Relation::location) {
    targets.push_back(*goal.point);
  } else if (goal.relation == Relation::between) {
    targets.push_back(0.5 * (marks[0].pose.position() + marks[1].pose.position()));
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
  const std::string where = goal_phrase(goal);
  for (const Vec2 target : targets) {
    // point_beside measured from the landmark's footprint to the box's centre; the box
    // reaches out by its own half side in the square's directions.
    if (!box_fits(scene.room, obs, {target, box.size, box.pose.yaw})) continue;
    const auto plan = plan_box_path(
        {scene.room, obs, box.footprint(), target, robot.size / 2, robot_radius(robot)});
    if (!plan) continue;
    if (plan->empty()) return {Status::done, "left " + mention + " where it was, " + where, {}, {}};
    const PushRun run = push_legs(box.name, *plan, speed, ctx);
    return push_clause(run, mention, where, box.pose.position(), plan->front().heading, "", ctx,
                       box.name);
  }
  if (goal.relation == Relation::location && world::wall_clearance(scene.room, *goal.point) < 0.0)
    return refused("I can't push " + mention + " " + where + ": that is outside the room.");
  return refused("I can't push " + mention + " " + where + ": there is no room or no way.");
}

}  // namespace construe::solver::detail
