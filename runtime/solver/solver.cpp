// The solver's entry point: requests, addressees, conditionals, clarification turns.
#include "construe/solver/solver.hpp"

#include <algorithm>

#include "internal.hpp"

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

Verdict refused(Phrase said) {
  return {Status::refused, std::move(said), {}, {}};
}
Verdict failed(Phrase said) {
  return {Status::error, std::move(said), {}, {}};
}
Verdict done(Phrase said) {
  return {Status::done, std::move(said), {}, {}};
}
Verdict answered(Phrase said, nlohmann::json answer) {
  return {Status::answered, std::move(said), std::move(answer), {}};
}

Phrase with_detail(outcome::Kind k, std::string detail) {
  Phrase p = phrase(k);
  p.detail = std::move(detail);
  return p;
}

Phrase because_of(outcome::Kind k, Phrase reason) {
  Phrase p = phrase(k);
  p.because.push_back(std::move(reason));
  return p;
}

Phrase which_question(const ObjectDescriptor& described,
                      const std::vector<std::string>& candidates) {
  Phrase p = phrase(outcome::Kind::clarify);
  p.description = described;
  p.candidates = candidates;
  return p;
}

Phrase unknown_description(const ObjectDescriptor& described) {
  Phrase p = phrase(outcome::Kind::unknown);
  p.description = described;
  return p;
}

Verdict unresolved(const Found& found) {
  if (const auto* a = std::get_if<Ambiguous>(&found)) {
    return {Status::clarify, which_question(a->described, a->candidates), {}, *a};
  }
  if (const auto* u = std::get_if<Unknown>(&found))
    return refused(unknown_description(u->described));
  return failed(
      with_detail(outcome::Kind::internal, "a resolved descriptor reported as unresolved"));
}

std::variant<std::vector<world::ObjectInfo>, Verdict> objects_meant(const ObjectDescriptor& d,
                                                                    Context& ctx) {
  if (d.hearer) {  // "you": the robot spoken to
    if (const auto me = ctx.world.object(ctx.robot)) return std::vector<world::ObjectInfo>{*me};
    return refused(phrase(outcome::Kind::no_robot));
  }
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
    return detail::refused(phrase(outcome::Kind::no_robot));
  }
  for (const ObjectDescriptor& d : r.addressees) {
    auto meant = detail::objects_meant(d, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    for (const world::ObjectInfo& o : std::get<std::vector<world::ObjectInfo>>(meant)) {
      if (o.body != world::BodyKind::robot) {
        Phrase p = phrase(outcome::Kind::not_a_robot);
        p.subject = named(o);
        return detail::refused(std::move(p));
      }
      if (std::find(robots.begin(), robots.end(), o.name) == robots.end()) robots.push_back(o.name);
    }
  }
  return robots;
}

// Runs the process for every robot spoken to: "I pushed ..." (one robot) or "robot1 moved
// ... and robot2 moved ...", one `acted` or `robot_acted` phrase each.
std::variant<std::vector<Phrase>, Verdict> run_for_robots(const Process& p,
                                                          const std::vector<std::string>& robots,
                                                          Context& ctx) {
  std::vector<Phrase> parts;
  for (const std::string& r : robots) {
    ctx.robot = r;
    Verdict v = detail::run_process(p, ctx);
    if (v.status != Status::done) return v;
    Phrase actor = phrase(robots.size() == 1 ? outcome::Kind::acted : outcome::Kind::robot_acted);
    if (robots.size() > 1) actor.subject = named(ctx.robot_info());
    actor.parts.push_back(std::move(v.said));
    parts.push_back(std::move(actor));
  }
  return parts;
}

Verdict run_command(const Request& r, Context& ctx) {
  auto robots = addressed_robots(r, ctx);
  if (auto* v = std::get_if<Verdict>(&robots)) return *v;
  auto parts = run_for_robots(*r.process, std::get<std::vector<std::string>>(robots), ctx);
  if (auto* v = std::get_if<Verdict>(&parts)) return *v;
  Phrase ok = phrase(outcome::Kind::done);
  ok.parts = std::move(std::get<std::vector<Phrase>>(parts));
  return detail::done(std::move(ok));
}

Verdict run_conditional(const Request& r, Context& ctx) {
  auto robots = addressed_robots(r, ctx);
  if (auto* v = std::get_if<Verdict>(&robots)) return *v;
  const auto& names = std::get<std::vector<std::string>>(robots);
  ctx.robot = names.front();  // the condition is seen from the first robot
  auto truth = detail::evaluate(*r.condition, ctx);
  if (auto* v = std::get_if<Verdict>(&truth)) return *v;
  detail::Truth& t = std::get<detail::Truth>(truth);
  if (!t.value) {
    return detail::answered(detail::because_of(outcome::Kind::conditional_not, t.statement),
                            {{"value", false}});
  }
  auto parts = run_for_robots(*r.process, names, ctx);
  if (auto* v = std::get_if<Verdict>(&parts)) return *v;
  Phrase so = detail::because_of(outcome::Kind::conditional_done, std::move(t.statement));
  so.parts = std::move(std::get<std::vector<Phrase>>(parts));
  Verdict v = detail::done(std::move(so));
  v.answer = {{"value", true}};
  return v;
}

// A question or statement addressed to a robot ("Robot2, where are you?") is answered from
// that robot: "you" is it, and it is the viewer. The verdict to give instead when the
// addressee is not one robot here.
std::optional<Verdict> hear_as_addressed(const Request& r, Context& ctx) {
  if (r.addressees.empty()) return std::nullopt;
  auto robots = addressed_robots(r, ctx);
  if (auto* v = std::get_if<Verdict>(&robots)) return *v;
  ctx.robot = std::get<std::vector<std::string>>(robots).front();
  return std::nullopt;
}

// The specializer's reason when it gives one; its `missing` is for developers, in English.
Verdict run_not_understood(const Request& r) {
  using request::Unmatched;
  if (r.reason) {
    switch (*r.reason) {
      case Unmatched::no_analysis:
        return detail::failed(phrase(outcome::Kind::not_understood));
      case Unmatched::no_meaning:
        return detail::failed(phrase(outcome::Kind::no_meaning));
      case Unmatched::no_template:
        return detail::failed(phrase(outcome::Kind::no_template));
      case Unmatched::required_field:
        return detail::failed(phrase(outcome::Kind::required_field));
    }
  }
  if (r.missing.empty()) return detail::failed(phrase(outcome::Kind::not_understood));
  Phrase p = phrase(outcome::Kind::not_found);
  p.names = r.missing;
  return detail::failed(std::move(p));
}

// Keeps what a command carried out; what an undo took back (entries after `started`) goes.
void remember_carried(Session& session, double started, double ended,
                      const std::vector<Action>& actions, const Phrase& said) {
  std::erase_if(session.carried, [started](const Carried& c) { return c.time > started + 1e-9; });
  Carried c;
  c.time = ended;
  for (const Action& a : actions) {
    if (std::find(c.robots.begin(), c.robots.end(), a.robot) == c.robots.end())
      c.robots.push_back(a.robot);
  }
  c.clauses = said.parts;
  session.carried.push_back(std::move(c));
  if (session.carried.size() > kCarriedKept) session.carried.erase(session.carried.begin());
}

Outcome run_request(const Request& r, world::RobotApi& world, Session& session,
                    const TypeOracle& isa) {
  Context ctx{world, isa, session.rng, {}, first_robot(world).value_or(""), {}};
  const world::Snapshot before = world.snapshot();
  const double started = world.time();
  Verdict v;
  switch (r.type) {
    case PredicateType::command:
      v = run_command(r, ctx);
      break;
    case PredicateType::conditional:
      v = run_conditional(r, ctx);
      break;
    case PredicateType::query:
      if (auto refused = hear_as_addressed(r, ctx)) {
        v = std::move(*refused);
      } else if (r.query->predication.activity) {
        v = detail::answer_activity(*r.query->predication.activity, ctx, session.carried);
      } else {
        v = detail::answer_query(*r.query, ctx);
      }
      break;
    case PredicateType::assertion:
      if (auto refused = hear_as_addressed(r, ctx)) {
        v = std::move(*refused);
      } else {
        v = detail::answer_assertion(*r.assertion, ctx);
      }
      break;
    case PredicateType::not_understood:
      v = run_not_understood(r);
      break;
    case PredicateType::fragment:
      v = detail::failed(detail::with_detail(outcome::Kind::internal, "fragment outside a dialog"));
      break;
  }
  const bool failed = v.status != Status::done && v.status != Status::answered;
  if (failed && !ctx.actions.empty()) {
    world.restore(before);  // all or nothing: the world is as it was
    ctx.actions.clear();
  }
  if (v.status == Status::done) {
    world.settle();
    if (!ctx.actions.empty()) remember_carried(session, started, world.time(), ctx.actions, v.said);
  }
  Outcome out;
  out.status = v.status;
  out.said.push_back(std::move(v.said));
  out.actions = ctx.actions;
  out.answer = v.answer;
  out.grounded = std::move(ctx.grounded);
  if (v.status == Status::clarify && v.ambiguous) {
    out.pending = Pending{r, v.ambiguous->pointer, v.ambiguous->candidates};
    session.pending = out.pending;
  }
  out.world = world.objects();
  return out;
}

Outcome plain(Status s, std::vector<Phrase> said, const world::RobotApi& world) {
  Outcome out;
  out.status = s;
  out.said = std::move(said);
  out.world = world.objects();
  return out;
}

// The pending descriptor with the fragment's words added ("the small one": size small).
// Empty when the fragment names a type that cannot be the one asked about.
std::optional<ObjectDescriptor> merge(const ObjectDescriptor& pending,
                                      const ObjectDescriptor& fragment, const TypeOracle& isa) {
  ObjectDescriptor merged = pending;
  if (fragment.referent) merged.referent = fragment.referent;
  if (fragment.color) merged.color = fragment.color;
  if (fragment.size) merged.size = fragment.size;
  if (fragment.stated.degree) {
    merged.degree = fragment.degree;
    merged.stated.degree = true;
  }
  if (fragment.location) merged.location = fragment.location;
  // A more specific category narrows the question; a more general one ("the small one",
  // of the task's general type) leaves it.
  const std::string& ft = fragment.type;
  const std::string& pt = pending.type;
  if (ft != pt) {
    if (isa(ft, pt)) {
      merged.type = ft;
    } else if (!isa(pt, ft)) {
      return std::nullopt;
    }
  }
  return merged;
}

// Asks the pending question again, after `why` (none when there is nothing to add).
Outcome ask_again(const Pending& p, std::optional<Phrase> why, world::RobotApi& world,
                  Session& session) {
  const json pending = request::to_json(p.request);
  const json::json_pointer at(p.pointer);
  ObjectDescriptor described;
  if (pending.contains(at)) {
    auto desc = request::object_from_json(pending.at(at), p.pointer);
    if (desc) described = desc.value();
  }
  std::vector<Phrase> said;
  if (why) said.push_back(std::move(*why));
  said.push_back(detail::which_question(described, p.candidates));
  Outcome out = plain(Status::clarify, std::move(said), world);
  out.pending = p;
  session.pending = p;
  return out;
}

// `completed` with the descriptor at `pointer` replaced, read back as a request.
request::Parsed<Request> with_descriptor(json completed, const std::string& pointer,
                                         const ObjectDescriptor& d) {
  completed[json::json_pointer(pointer)] = request::to_json(d);
  return request::from_json(completed);
}

Outcome complete_pending(const Request& r, world::RobotApi& world, Session& session,
                         const TypeOracle& isa) {
  if (!session.pending) {
    Phrase none = phrase(outcome::Kind::no_question);
    none.description = *r.fragment;
    return plain(Status::error, {std::move(none)}, world);
  }
  const Pending p = *session.pending;
  const json pending = request::to_json(p.request);
  const json::json_pointer at(p.pointer);
  if (!pending.contains(at)) {
    return plain(Status::error,
                 {detail::with_detail(outcome::Kind::internal, "the pending request is unusable")},
                 world);
  }
  auto asked = request::object_from_json(pending.at(at), p.pointer);
  const auto merged =
      asked ? merge(asked.value(), *r.fragment, isa) : std::optional<ObjectDescriptor>{};
  if (!merged) return ask_again(p, phrase(outcome::Kind::not_one_of_them), world, session);
  auto desc = request::object_from_json(request::to_json(*merged), p.pointer);
  if (!desc) {
    return plain(Status::error,
                 {detail::with_detail(outcome::Kind::bad_answer, desc.error().message)}, world);
  }
  Context ctx{world, isa, session.rng, {}, first_robot(world).value_or(""), {}};
  Found found = find_matches(desc.value(), ctx.scene(), session.rng);
  auto completed = with_descriptor(pending, p.pointer, desc.value());
  if (!completed) {
    return plain(Status::error,
                 {detail::with_detail(outcome::Kind::bad_answer, completed.error().message)},
                 world);
  }
  if (const auto* a = std::get_if<Ambiguous>(&found)) {
    return ask_again({completed.value(), a->pointer, a->candidates}, std::nullopt, world, session);
  }
  if (const auto* u = std::get_if<Unknown>(&found)) {
    return ask_again(p, detail::unknown_description(u->described), world, session);
  }
  const Scene scene = ctx.scene();
  std::vector<std::string> hits;
  for (std::size_t i : std::get<Matches>(found).objects) {
    const std::string& name = scene.objects[i].name;
    if (std::find(p.candidates.begin(), p.candidates.end(), name) != p.candidates.end())
      hits.push_back(name);
  }
  if (hits.empty()) {
    Phrase none = phrase(outcome::Kind::none_of_them);
    none.description = desc.value();
    none.description->givenness = Givenness::definite;
    return ask_again(p, std::move(none), world, session);
  }
  if (hits.size() > 1)
    return ask_again({completed.value(), p.pointer, hits}, std::nullopt, world, session);
  ObjectDescriptor found_one = desc.value();
  found_one.referent = hits.front();
  session.pending.reset();
  auto request = with_descriptor(pending, p.pointer, found_one);
  if (!request) {
    return plain(
        Status::error,
        {detail::with_detail(outcome::Kind::internal, "the completed request is unusable")}, world);
  }
  Outcome out = run_request(request.value(), world, session, isa);
  out.ntuple = request::to_json(request.value());
  return out;
}

}  // namespace

Outcome solve(const Request& request, world::RobotApi& world, Session& session,
              const TypeOracle& isa) {
  if (request.type == PredicateType::fragment)
    return complete_pending(request, world, session, isa);
  session.pending.reset();
  return run_request(request, world, session, isa);
}

Outcome solve(const json& ntuple, const request::Units& units, world::RobotApi& world,
              Session& session, const TypeOracle& isa) {
  auto request = request::from_json(ntuple, units);
  Outcome out;
  if (request) {
    out = solve(request.value(), world, session, isa);
  } else {
    out = refused_ntuple(request.error(), world);
  }
  if (!out.ntuple.is_object()) out.ntuple = ntuple;
  return out;
}

Outcome refused_ntuple(const request::Error& e, const world::RobotApi& world) {
  return plain(
      Status::error,
      {detail::with_detail(outcome::Kind::bad_ntuple,
                           (e.pointer.empty() ? std::string("/") : e.pointer) + ": " + e.message)},
      world);
}

}  // namespace construe::solver
