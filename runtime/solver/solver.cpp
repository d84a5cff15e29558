// The solver's entry point: requests, addressees, conditionals, clarification turns.
#include "construe/solver/solver.hpp"

#include <algorithm>

#include "internal.hpp"
#include "words.hpp"

namespace construe::solver {

namespace detail {

Scene Context::scene() const {
  Scene s;
  s.objects = world.objects();
  s.room = world.room();
  s.isa = isa;
  if (const auto p = world.pose(robot)) s.viewer = p->position();
  return s;
}

world::ObjectInfo Context::robot_info() const {
  return *world.object(robot);
}

Verdict refused(std::string reply) {
  return {Status::refused, std::move(reply), {}, {}};
}
Verdict failed(std::string reply) {
  return {Status::error, std::move(reply), {}, {}};
}

std::string which_question(const std::string& words, const std::vector<std::string>& candidates) {
  return "Which " + words + " do you mean: " + join_words(candidates, "or") + "?";
}

Verdict unresolved(const Found& found) {
  if (const auto* a = std::get_if<Ambiguous>(&found)) {
    return {Status::clarify, which_question(a->words, a->candidates), {}, *a};
  }
  if (const auto* u = std::get_if<Unknown>(&found)) {
    return refused("Sorry, I don't know what '" + u->words + "' is.");
  }
  return failed("internal: a resolved descriptor reported as unresolved");
}

std::variant<std::vector<world::ObjectInfo>, Verdict> objects_meant(const ObjectDescriptor& d,
                                                                    Context& ctx) {
  const Scene scene = ctx.scene();
  Found found = resolve(d, scene, ctx.rng);
  if (!std::holds_alternative<Matches>(found)) return unresolved(found);
  std::vector<world::ObjectInfo> out;
  for (std::size_t i : std::get<Matches>(found).objects)
    out.push_back(scene.objects[i]);
  if (out.size() == 1 && d.number == Number::singular && !d.pointer.empty())
    ctx.grounded.push_back({d.pointer, out.front().name});
  return out;
}

}  // namespace detail

namespace {

using detail::Context;
using detail::Verdict;
using nlohmann::json;

std::optional<std::string> first_robot(const world::RobotApi& w) {
  for (const world::ObjectInfo& o : w.objects()) {
    if (o.body == world::BodyKind::robot) return o.name;
  }
  return std::nullopt;
}

// The robots spoken to, or the verdict to give instead.
std::variant<std::vector<std::string>, Verdict> addressed_robots(const Request& r, Context& ctx) {
  std::vector<std::string> robots;
  if (r.addressees.empty()) {
    if (auto first = first_robot(ctx.world)) return std::vector<std::string>{*first};
    return detail::refused("There is no robot here to do that.");
  }
  for (const ObjectDescriptor& d : r.addressees) {
    auto meant = detail::objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    for (const world::ObjectInfo& o : std::get<std::vector<world::ObjectInfo>>(meant)) {
      if (o.body != world::BodyKind::robot) return detail::refused(o.name + " is not a robot.");
      if (std::find(robots.begin(), robots.end(), o.name) == robots.end()) robots.push_back(o.name);
    }
  }
  return robots;
}

// Runs the process for every robot spoken to; the reply is "I pushed ..." (one robot) or
// "robot1 moved ... and robot2 moved ...", without the "OK, " and the full stop.
Verdict run_for_robots(const Process& p, const std::vector<std::string>& robots, Context& ctx) {
  std::vector<std::string> parts;
  for (const std::string& r : robots) {
    ctx.robot = r;
    Verdict v = detail::run_process(p, ctx);
    if (v.status != Status::done) return v;
    parts.push_back((robots.size() == 1 ? "I " : r + " ") + v.reply);
  }
  return {Status::done, join_words(parts), {}, {}};
}

Verdict run_command(const Request& r, Context& ctx) {
  auto robots = addressed_robots(r, ctx);
  if (auto* v = std::get_if<Verdict>(&robots)) return *v;
  Verdict v = run_for_robots(*r.process, std::get<std::vector<std::string>>(robots), ctx);
  if (v.status == Status::done) v.reply = "OK, " + v.reply + ".";
  return v;
}

Verdict run_conditional(const Request& r, Context& ctx) {
  auto robots = addressed_robots(r, ctx);
  if (auto* v = std::get_if<Verdict>(&robots)) return *v;
  const auto& names = std::get<std::vector<std::string>>(robots);
  ctx.robot = names.front();  // the condition is seen from the first robot
  auto truth = detail::evaluate(*r.condition, ctx);
  if (auto* v = std::get_if<Verdict>(&truth)) return *v;
  const detail::Truth& t = std::get<detail::Truth>(truth);
  if (!t.value) {
    return {
        Status::answered, "I did nothing, because " + t.statement + ".", {{"value", false}}, {}};
  }
  Verdict v = run_for_robots(*r.process, names, ctx);
  if (v.status == Status::done) {
    v.reply = capitalize(t.statement) + ", so " + v.reply + ".";
    v.answer = {{"value", true}};
  }
  return v;
}

Verdict run_not_understood(const Request& r) {
  if (r.missing.empty()) return detail::failed("Sorry, I did not understand that.");
  return detail::failed("Sorry, I did not understand that: I could not find " +
                        join_words(r.missing) + ".");
}

Outcome run_request(const json& ntuple, const Request& r, world::RobotApi& world, Session& session,
                    const TypeOracle& isa) {
  Context ctx{world, isa, session.rng, {}, first_robot(world).value_or(""), {}};
  const world::Snapshot before = world.snapshot();
  Verdict v;
  switch (r.type) {
    case PredicateType::command:
      v = run_command(r, ctx);
      break;
    case PredicateType::conditional:
      v = run_conditional(r, ctx);
      break;
    case PredicateType::query:
      v = detail::answer_query(*r.query, ctx);
      break;
    case PredicateType::assertion:
      v = detail::answer_assertion(*r.assertion, ctx);
      break;
    case PredicateType::not_understood:
      v = run_not_understood(r);
      break;
    case PredicateType::fragment:
      v = detail::failed("internal: fragment outside a dialog");
      break;
  }
  const bool failed = v.status != Status::done && v.status != Status::answered;
  if (failed && !ctx.actions.empty()) {
    world.restore(before);  // all or nothing: the world is as it was
    ctx.actions.clear();
  }
  if (v.status == Status::done) world.settle();
  Outcome out;
  out.status = v.status;
  out.reply = v.reply;
  out.actions = ctx.actions;
  out.answer = v.answer;
  out.ntuple = ntuple;
  out.grounded = std::move(ctx.grounded);
  if (v.status == Status::clarify && v.ambiguous) {
    out.pending = Pending{ntuple, v.ambiguous->pointer, v.ambiguous->candidates};
    session.pending = out.pending;
  }
  out.world = world.objects();
  return out;
}

Outcome plain(Status s, std::string reply, const json& ntuple, const world::RobotApi& world) {
  Outcome out;
  out.status = s;
  out.reply = std::move(reply);
  out.ntuple = ntuple;
  out.world = world.objects();
  return out;
}

// The pending descriptor with the fragment's words added ("the small one": size small).
// Empty when the fragment names a type that cannot be the one asked about.
std::optional<json> merge(const json& pending, const json& fragment, const TypeOracle& isa) {
  json merged = pending;
  for (const auto& [key, value] : fragment.items()) {
    if (key == "type" || key == "givenness" || key == "number" || key == "pronoun" ||
        key == "anaphoric_one") {
      continue;
    }
    merged[key] = value;
  }
  const std::string ft = fragment.value("type", "");
  const std::string pt = pending.value("type", "");
  const bool top = std::find(kTopTypes.begin(), kTopTypes.end(), ft) != kTopTypes.end();
  if (!top && ft != pt) {
    if (isa(ft, pt)) {
      merged["type"] = ft;
    } else if (!isa(pt, ft)) {
      return std::nullopt;
    }
  }
  return merged;
}

Outcome ask_again(const Pending& p, const std::string& why, const json& ntuple,
                  world::RobotApi& world, Session& session) {
  const json& d = p.ntuple.at(json::json_pointer(p.pointer));
  auto desc = parse_object(d, p.pointer);
  const std::string words = desc ? describe(desc.value()) : d.value("type", "one");
  Outcome out = plain(Status::clarify, why + " " + detail::which_question(words, p.candidates),
                      ntuple, world);
  out.pending = p;
  session.pending = p;
  return out;
}

Outcome complete_pending(const json& ntuple, const Request& r, world::RobotApi& world,
                         Session& session, const TypeOracle& isa) {
  if (!session.pending) {
    return plain(Status::error,
                 "There is no question of mine that '" + describe(*r.fragment) + "' answers.",
                 ntuple, world);
  }
  const Pending p = *session.pending;
  const json::json_pointer at(p.pointer);
  const auto merged = merge(p.ntuple.at(at), ntuple.at("fragment"), isa);
  if (!merged) {
    return ask_again(p, "That is not one of them.", ntuple, world, session);
  }
  auto desc = parse_object(*merged, p.pointer);
  if (!desc) {
    return plain(Status::error, "I can't use that answer: " + desc.error().message + ".", ntuple,
                 world);
  }
  Context ctx{world, isa, session.rng, {}, first_robot(world).value_or(""), {}};
  Found found = find_matches(desc.value(), ctx.scene(), session.rng);
  json completed = p.ntuple;
  completed[at] = *merged;
  if (const auto* a = std::get_if<Ambiguous>(&found)) {
    Pending inner{completed, a->pointer, a->candidates};
    return ask_again(inner, "", ntuple, world, session);
  }
  if (const auto* u = std::get_if<Unknown>(&found)) {
    return ask_again(p, "Sorry, I don't know what '" + u->words + "' is.", ntuple, world, session);
  }
  const Scene scene = ctx.scene();
  std::vector<std::string> hits;
  for (std::size_t i : std::get<Matches>(found).objects) {
    const std::string& name = scene.objects[i].name;
    if (std::find(p.candidates.begin(), p.candidates.end(), name) != p.candidates.end())
      hits.push_back(name);
  }
  if (hits.empty()) {
    return ask_again(p, "None of them is the " + describe(desc.value()) + ".", ntuple, world,
                     session);
  }
  if (hits.size() > 1) return ask_again({completed, p.pointer, hits}, "", ntuple, world, session);
  completed[at]["referent"] = hits.front();
  session.pending.reset();
  auto request = parse_request(completed);
  if (!request)
    return plain(Status::error, "internal: the completed request is unusable", completed, world);
  return run_request(completed, request.value(), world, session, isa);
}

std::string trim(std::string s) {
  while (!s.empty() && s.front() == ' ')
    s.erase(0, 1);
  return s;
}

}  // namespace

Outcome solve(const json& ntuple, world::RobotApi& world, Session& session, const TypeOracle& isa) {
  auto request = parse_request(ntuple);
  if (!request) {
    const NtupleError& e = request.error();
    return plain(Status::error,
                 "I can't use this n-tuple: " + (e.pointer.empty() ? std::string("/") : e.pointer) +
                     ": " + e.message + ".",
                 ntuple, world);
  }
  if (request.value().type == PredicateType::fragment) {
    Outcome o = complete_pending(ntuple, request.value(), world, session, isa);
    o.reply = trim(o.reply);
    return o;
  }
  session.pending.reset();
  return run_request(ntuple, request.value(), world, session, isa);
}

}  // namespace construe::solver
