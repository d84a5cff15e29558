// Turning in place: to a compass heading, to a side of the way the robot faces, or to face
// an object. Only the robot's yaw changes (world::RobotApi::turn_to).
#include <numbers>

#include "construe/solver/ntuple.hpp"
#include "internal.hpp"

namespace construe::solver::detail {

namespace {

using request::Rotation;
using world::ObjectInfo;
using world::Vec2;

constexpr double kQuarterTurn = std::numbers::pi / 2.0;

double rotation_angle(Rotation r) {
  switch (r) {
    case Rotation::left:
      return kQuarterTurn;  // yaw grows counter-clockwise
    case Rotation::right:
      return -kQuarterTurn;
    case Rotation::around:
      return 2.0 * kQuarterTurn;
  }
  return 0.0;
}

outcome::Kind rotation_kind(Rotation r) {
  switch (r) {
    case Rotation::left:
      return outcome::Kind::turned_left;
    case Rotation::right:
      return outcome::Kind::turned_right;
    case Rotation::around:
      return outcome::Kind::turned_around;
  }
  return outcome::Kind::internal;
}

Verdict turn_robot(Context& ctx, double yaw, Phrase said) {
  const world::MotionResult r = ctx.world.turn_to(ctx.robot, world::wrap_angle(yaw));
  if (r.status == world::MotionStatus::not_a_robot) {
    Phrase no = phrase(outcome::Kind::cannot_move_itself);
    no.subject = named(ctx.robot_info());
    return refused(std::move(no));
  }
  Action a;
  a.robot = ctx.robot;
  a.action = ActionKind::turn;
  a.yaw = ctx.robot_info().pose.yaw;
  a.result =
      r.status == world::MotionStatus::reached ? ActionResult::reached : ActionResult::blocked;
  ctx.actions.push_back(a);
  return done(std::move(said));
}

}  // namespace

Verdict run_turn(const Process& p, Context& ctx) {
  const ObjectInfo robot = ctx.robot_info();
  if (p.heading) {
    Phrase said = phrase(outcome::Kind::turned_to);
    said.heading = *p.heading;
    return turn_robot(ctx, world::yaw_of(unit_vector(*p.heading)), std::move(said));
  }
  if (p.rotation) {
    return turn_robot(ctx, robot.pose.yaw + rotation_angle(*p.rotation),
                      phrase(rotation_kind(*p.rotation)));
  }
  if (p.facing) {
    auto meant = objects_meant(*p.facing, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    const ObjectInfo target = std::get<std::vector<ObjectInfo>>(meant).front();
    const Vec2 toward = target.pose.position() - robot.pose.position();
    if (world::norm(toward) < 1e-6) return done(phrase(outcome::Kind::wont_do));
    Phrase said = phrase(outcome::Kind::turned_toward);
    said.object = mention(*p.facing, target);
    return turn_robot(ctx, world::yaw_of(toward), std::move(said));
  }
  return failed(with_detail(outcome::Kind::no_direction, p.pointer));
}

}  // namespace construe::solver::detail
