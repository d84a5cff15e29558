// Shared by the solver's own files only (not part of its interface).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "construe/solver/ntuple.hpp"
#include "construe/solver/solver.hpp"
#include "construe/world/world.hpp"
#include "resolve.hpp"

namespace construe::solver::detail {

// What one part of a request came to. For a command step that worked, `said` is a
// clause ("pushed box4 1.0 m south") that the caller puts into a sentence; otherwise it
// is the whole reply.
struct Verdict {
  Status status = Status::done;
  Phrase said;
  nlohmann::json answer;
  std::optional<Ambiguous> ambiguous;  // status clarify
};

struct Context {
  world::RobotApi& world;
  const TypeOracle& isa;
  std::mt19937_64& rng;
  std::vector<Action> actions;
  std::string robot;  // who acts now (and whose view behind/in front/left/right take)
  std::vector<Grounding> grounded;

  Scene scene() const;
  world::ObjectInfo robot_info() const;
};

Phrase which_question(const ObjectDescriptor& described,
                      const std::vector<std::string>& candidates);
Phrase unknown_description(const ObjectDescriptor& described);
// The verdict for a descriptor that did not resolve (Ambiguous or Unknown).
Verdict unresolved(const Found& found);
// Resolves a descriptor; the objects, or the verdict to give instead.
std::variant<std::vector<world::ObjectInfo>, Verdict> objects_meant(const ObjectDescriptor& d,
                                                                    Context& ctx);

Verdict refused(Phrase said);
Verdict failed(Phrase said);  // status error: the n-tuple is unusable
Verdict done(Phrase said);
Verdict answered(Phrase said, nlohmann::json answer);
// Shorthands for phrases with one detail or one nested reason.
Phrase with_detail(outcome::Kind k, std::string detail);
Phrase because_of(outcome::Kind k, Phrase reason);

// commands.cpp
Verdict run_process(const Process& p, Context& ctx);
Verdict run_conditional_step(const Process& p, Context& ctx);
// motion.cpp
Verdict move_to_goal(const LocationDescriptor& goal, double speed, Context& ctx);
Verdict move_by(Heading heading, double distance, double speed, Context& ctx);
// Drives the robot around every other object to `goal`, facing `yaw` at the end (else
// the way it went); backs away first from anything it touches.
Verdict travel(Context& ctx, world::Vec2 goal, std::optional<double> yaw, double speed);
double robot_radius(const world::ObjectInfo& robot);
std::vector<world::Footprint> obstacles(const Scene& scene, const std::vector<std::string>& skip);
double travel_speed(double speed);
double push_speed(double speed);
// turn.cpp
Verdict run_turn(const Process& p, Context& ctx);
// push.cpp
Verdict push_toward(const world::ObjectInfo& box, const Mention& mention, Heading h,
                    double distance, double speed, Context& ctx);
Verdict push_to_goal(const world::ObjectInfo& box, const Mention& mention,
                     const LocationDescriptor& goal, double speed, Context& ctx);

// A point at `gap` from the footprint of `f`, on the ray from its centre along `dir`.
world::Vec2 point_beside(const world::Footprint& f, world::Vec2 dir, double gap);

// questions.cpp
struct Truth {
  bool value = false;
  Phrase statement;  // what is the case: "the box near the green box is red"
};
std::variant<Truth, Verdict> evaluate(const Predication& p, Context& ctx);
Verdict answer_query(const Query& q, Context& ctx);
Verdict answer_assertion(const Predication& p, Context& ctx);
// "what did you do?", "what are you doing?": from the commands `carried` out, the last that
// moved or turned the robot in the context.
Verdict answer_activity(request::Activity asked, Context& ctx, const std::vector<Carried>& carried);

}  // namespace construe::solver::detail
