// Commands: processes (motion, caused motion, serial, stop) for the robot in the context.
#include <algorithm>

#include "internal.hpp"
#include "thresholds.hpp"
#include "words.hpp"

namespace construe::solver::detail {

namespace {

namespace th = thresholds;
using world::ObjectInfo;

// The robot a process names as its protagonist, when it names exactly one.
std::optional<Verdict> take_protagonist(const Process& p, Context& ctx) {
  if (!p.protagonist) return std::nullopt;
  auto meant = objects_meant(*p.protagonist, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  const auto& robots = std::get<std::vector<ObjectInfo>>(meant);
  if (robots.size() != 1) return std::nullopt;  // several: the addressees act in turn
  if (robots[0].body != world::BodyKind::robot)
    return refused(robots[0].name + " cannot move by itself.");
  ctx.robot = robots[0].name;
  return std::nullopt;
}

Verdict run_motion(const Process& p, Context& ctx) {
  if (p.goal) return move_to_goal(*p.goal, p.speed, ctx);
  if (p.heading) {
    return move_by(unit_vector(*p.heading), std::string(to_string(*p.heading)),
                   p.distance.value_or(th::kDefaultMoveDistance), p.speed, ctx);
  }
  return failed("The n-tuple asks to move but says neither where nor which way (" + p.pointer +
                ").");
}

Verdict run_caused_motion(const Process& p, Context& ctx) {
  if (p.acted_upon.empty())
    return failed("The n-tuple asks to move something but not what (" + p.pointer + ").");
  if (!p.goal && !p.heading) {
    return failed("The n-tuple asks to push but says neither where nor which way (" + p.pointer +
                  ").");
  }
  // Every member of a group is resolved before anything moves, so that a description
  // that fits nothing refuses the whole request.
  std::vector<std::pair<const ObjectDescriptor*, ObjectInfo>> boxes;
  for (const ObjectDescriptor& d : p.acted_upon) {
    auto meant = objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant))
      boxes.emplace_back(&d, o);
  }
  std::vector<std::string> clauses;
  for (const auto& [described, found] : boxes) {
    // The box as it is now: an earlier push of the group may have bumped it.
    const ObjectInfo box = ctx.world.object(found.name).value_or(found);
    // "it" twice would not say which went where: several pushed are named.
    const std::string mention_words =
        boxes.size() > 1 && described->pronoun ? box.name : mention(*described, box);
    if (box.body == world::BodyKind::robot) return refused("I can't push " + box.name + ".");
    Verdict v = p.goal ? push_to_goal(box, mention_words, *p.goal, p.speed, ctx)
                       : push_toward(box, mention_words, *p.heading,
                                     p.distance.value_or(th::kDefaultPushDistance), p.speed, ctx);
    if (v.status != Status::done) return v;
    clauses.push_back(v.reply);
  }
  return {Status::done, join_words(clauses), {}, {}};
}

}  // namespace

// A step that runs only when its condition holds; when it does not, the step does nothing
// and says why, so that a serial process goes on with the steps after it.
Verdict run_conditional_step(const Process& p, Context& ctx) {
  auto truth = evaluate(*p.condition, ctx);
  if (auto* v = std::get_if<Verdict>(&truth)) return *v;
  const Truth& t = std::get<Truth>(truth);
  if (!t.value) return {Status::done, "did nothing more, because " + t.statement, {}, {}};
  Verdict v = run_process(*p.consequence, ctx);
  if (v.status == Status::done) v.reply += ", since " + t.statement;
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
      out = {Status::done, "stopped", {}, {}};
      break;
    case ProcessKind::conditional:
      out = run_conditional_step(p, ctx);
      break;
    case ProcessKind::serial: {
      std::vector<std::string> clauses;
      for (const Process& step : p.steps) {
        Verdict v = run_process(step, ctx);
        if (v.status != Status::done) {
          ctx.robot = addressed;
          return v;
        }
        clauses.push_back(v.reply);
      }
      std::string joined;  // "moved to box1, then pushed it 1.0 m south"
      for (std::size_t i = 0; i < clauses.size(); ++i)
        joined += (i ? ", then " : "") + clauses[i];
      out = {Status::done, joined, {}, {}};
      break;
    }
  }
  ctx.robot = addressed;
  return out;
}

}  // namespace construe::solver::detail
