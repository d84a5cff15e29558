// Commands: processes (motion, caused motion, serial, stop, refrain) for the robot in the context.
#include <algorithm>

#include "internal.hpp"
#include "thresholds.hpp"

namespace construe::solver::detail {

namespace {

namespace th = thresholds;
using world::ObjectInfo;

Phrase said_of(outcome::Kind k, Mention subject) {
  Phrase p = phrase(k);
  p.subject = std::move(subject);
  return p;
}

// The robot a process names as its protagonist, when it names exactly one.
std::optional<Verdict> take_protagonist(const Process& p, Context& ctx) {
  if (!p.protagonist) return std::nullopt;
  auto meant = objects_meant(*p.protagonist, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  const auto& robots = std::get<std::vector<ObjectInfo>>(meant);
  if (robots.size() != 1) return std::nullopt;  // several: the addressees act in turn
  if (robots[0].body != world::BodyKind::robot)
    return refused(said_of(outcome::Kind::cannot_move_itself, named(robots[0])));
  ctx.robot = robots[0].name;
  return std::nullopt;
}

double speed_of(const Process& p) {
  return p.speed.value_or(th::kDefaultSpeed);
}

// The distance said, in metres, or `otherwise`.
double metres_of(const Process& p, double otherwise) {
  return p.distance ? p.distance->metres : otherwise;
}

Verdict run_motion(const Process& p, Context& ctx) {
  if (p.goal) return move_to_goal(*p.goal, speed_of(p), ctx);
  if (p.heading)
    return move_by(*p.heading, metres_of(p, th::kDefaultMoveDistance), speed_of(p), ctx);
  return failed(with_detail(outcome::Kind::no_direction, p.pointer));
}

Verdict run_caused_motion(const Process& p, Context& ctx) {
  if (p.acted_upon.empty()) return failed(with_detail(outcome::Kind::no_theme, p.pointer));
  if (!p.goal && !p.heading)
    return failed(with_detail(outcome::Kind::no_push_direction, p.pointer));
  // Every member of a group is resolved before anything moves, so that a description
  // that fits nothing refuses the whole request.
  std::vector<std::pair<const ObjectDescriptor*, ObjectInfo>> boxes;
  for (const ObjectDescriptor& d : p.acted_upon) {
    auto meant = objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant))
      boxes.emplace_back(&d, o);
  }
  Phrase clauses = phrase(outcome::Kind::together);
  for (const auto& [described, found] : boxes) {
    // The box as it is now: an earlier push of the group may have bumped it.
    const ObjectInfo box = ctx.world.object(found.name).value_or(found);
    // "it" twice would not say which went where: several pushed are named.
    const Mention said_as =
        boxes.size() > 1 && described->pronoun ? named(box) : mention(*described, box);
    if (box.body == world::BodyKind::robot) {
      Phrase no = phrase(outcome::Kind::cannot_push_robot);
      no.object = named(box);
      return refused(std::move(no));
    }
    Verdict v = p.goal ? push_to_goal(box, said_as, *p.goal, speed_of(p), ctx)
                       : push_toward(box, said_as, *p.heading,
                                     metres_of(p, th::kDefaultPushDistance), speed_of(p), ctx);
    if (v.status != Status::done) return v;
    clauses.parts.push_back(std::move(v.said));
  }
  if (clauses.parts.size() == 1) return done(std::move(clauses.parts.front()));
  return done(std::move(clauses));
}

// How a reply names what it will not push: as the descriptor picked it out when it fits one
// object, else by the words said ("the boxes"), so that a refusal to act needs no object
// to be there; none for a group or a description with no words of its own.
std::optional<Mention> not_acted_upon(const Process& p, Context& ctx) {
  if (p.acted_upon.size() != 1) return std::nullopt;
  const ObjectDescriptor& d = p.acted_upon.front();
  auto meant = objects_meant(d, ctx);
  if (const auto* found = std::get_if<std::vector<ObjectInfo>>(&meant); found && found->size() == 1)
    return mention(d, found->front());
  if (d.type.empty() || d.pronoun) return std::nullopt;
  return Mention{Mention::Form::description, "", d.type, d};
}

// "do not push the red box": nothing moves; the clause says what the robot will not do.
Verdict run_refrain(const Process& p, Context& ctx) {
  if (!p.refrained) return failed(with_detail(outcome::Kind::bad_ntuple, p.pointer));
  const Process& not_done = *p.refrained;
  if (auto v = take_protagonist(not_done, ctx)) return *v;
  switch (not_done.kind) {
    case ProcessKind::motion:
      return done(phrase(outcome::Kind::wont_move));
    case ProcessKind::turn:
      return done(phrase(outcome::Kind::wont_turn));
    case ProcessKind::caused_motion:
      if (auto object = not_acted_upon(not_done, ctx)) {
        Phrase p_said = phrase(outcome::Kind::wont_push);
        p_said.object = std::move(object);
        return done(std::move(p_said));
      }
      break;
    default:
      break;
  }
  return done(phrase(outcome::Kind::wont_do));
}

}  // namespace

// A step that runs only when its condition holds; when it does not, the step does nothing
// and says why, so that a serial process goes on with the steps after it.
Verdict run_conditional_step(const Process& p, Context& ctx) {
  auto truth = evaluate(*p.condition, ctx);
  if (auto* v = std::get_if<Verdict>(&truth)) return *v;
  Truth& t = std::get<Truth>(truth);
  if (!t.value) return done(because_of(outcome::Kind::step_skipped, std::move(t.statement)));
  Verdict v = run_process(*p.consequence, ctx);
  if (v.status == Status::done) {
    Phrase since = because_of(outcome::Kind::step_since, std::move(t.statement));
    since.parts.push_back(std::move(v.said));
    v.said = std::move(since);
  }
  return v;
}

Verdict run_process(const Process& p, Context& ctx) {
  const std::string addressed = ctx.robot;
  if (auto v = take_protagonist(p, ctx)) return *v;
  Verdict out;
  switch (p.kind) {
    case ProcessKind::motion:
      out = run_motion(p, ctx);
      break;
    case ProcessKind::caused_motion:
      out = run_caused_motion(p, ctx);
      break;
    case ProcessKind::stop:
      out = done(phrase(outcome::Kind::stopped));
      break;
    case ProcessKind::refrain:
      out = run_refrain(p, ctx);
      break;
    case ProcessKind::turn:
      out = run_turn(p, ctx);
      break;
    case ProcessKind::conditional:
      out = run_conditional_step(p, ctx);
      break;
    case ProcessKind::serial: {
      Phrase steps = phrase(outcome::Kind::serial);  // "moved to box1, then pushed it south"
      for (const Process& step : p.steps) {
        Verdict v = run_process(step, ctx);
        if (v.status != Status::done) {
          ctx.robot = addressed;
          return v;
        }
        steps.parts.push_back(std::move(v.said));
      }
      out = done(std::move(steps));
      break;
    }
  }
  ctx.robot = addressed;
  return out;
}

}  // namespace construe::solver::detail
