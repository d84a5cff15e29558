// The problem solver: one n-tuple in, one outcome out. It resolves the n-tuple's
// descriptors against the world, answers questions, evaluates conditions, plans and runs
// commands through the Robot API, and asks back when a definite description is
// ambiguous, keeping the request so that the next fragment ("the small one") completes it.
// See docs/solver.md.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "construe/request/request.hpp"
#include "construe/solver/phrase.hpp"
#include "construe/solver/type_oracle.hpp"
#include "construe/world/world.hpp"

namespace construe::solver {

enum class Status { done, answered, clarify, refused, error };
std::string_view to_string(Status s);

// One thing a robot did, and how it ended.
enum class ActionKind { move_to, back_off, push, turn };
enum class ActionResult { reached, blocked, stopped_at_wall };
std::string_view to_string(ActionKind k);
std::string_view to_string(ActionResult r);

struct Action {
  std::string robot;
  ActionKind action = ActionKind::move_to;
  std::vector<world::Vec2> path;   // move_to: the planned waypoints, start first
  std::string object;              // push: the box
  std::optional<Heading> heading;  // push
  double distance = 0.0;           // push: asked (m); back_off: driven backwards (m)
  double moved = 0.0;              // push: how far the box actually went that way (m)
  double yaw = 0.0;                // turn: the heading reached (radians)
  ActionResult result = ActionResult::reached;
};

// A clarification question waiting for its answer.
struct Pending {
  request::Request request;             // the request, as far as it is known
  std::string pointer;                  // JSON pointer of the ambiguous descriptor in it
  std::vector<std::string> candidates;  // the objects it could mean
};

// A definite or indefinite descriptor of the n-tuple and the one object it was found to be.
struct Grounding {
  std::string pointer;  // JSON pointer of the descriptor in the n-tuple
  std::string object;
};

struct Outcome {
  Status status = Status::error;
  // What the solver has to say, one phrase a sentence; the reply stage (reply/reply.hpp)
  // words it into `reply`, which the solver leaves empty.
  std::vector<Phrase> said;
  std::string reply;
  std::vector<Action> actions;
  nlohmann::json answer;           // questions: {"value": true}, {"objects": [...]}, ...
  std::optional<Pending> pending;  // status clarify
  // The n-tuple acted on when it is not the one given: a request completed by a
  // clarification's answer. Null otherwise (the n-tuple JSON overload of solve() sets it).
  nlohmann::json ntuple;
  std::vector<world::ObjectInfo> world;  // the world after the actions
  // The singular descriptors resolved on the way, in order, so that the dialog's discourse
  // can bind later pronouns to the objects rather than to their descriptions.
  std::vector<Grounding> grounded;
};

// What lasts from one n-tuple to the next in a dialog: the open question and the
// generator that picks among indefinite matches.
// A command a robot carried out: the clauses of the reply that said so ("I pushed the blue
// box 1.0 m north") and the world's time when it ended, for "what did you do?".
struct Carried {
  double time = 0.0;
  std::vector<std::string> robots;  // the robots that moved or turned
  std::vector<Phrase> clauses;      // the parts of the `done` phrase
};

struct Session {
  explicit Session(std::uint64_t seed = 1) : rng(seed) {}
  std::optional<Pending> pending;
  std::mt19937_64 rng;
  // The commands carried out, oldest first (at most kCarriedKept). An entry later than the
  // world's time was undone (the world was restored to a snapshot before it): it is skipped,
  // and dropped when the next command is carried out.
  std::vector<Carried> carried;
};
inline constexpr std::size_t kCarriedKept = 16;

// Handles one request. A "fragment" request answers session.pending when there is one.
// A refused or clarifying command leaves the world as it was.
Outcome solve(const request::Request& request, world::RobotApi& world, Session& session,
              const TypeOracle& isa = default_isa);
// The same for an n-tuple's JSON, read with request::from_json and the task's units (an
// n-tuple that does not hold is an error outcome naming the field); the outcome's ntuple is
// the one acted on.
Outcome solve(const nlohmann::json& ntuple, const request::Units& units, world::RobotApi& world,
              Session& session, const TypeOracle& isa = default_isa);
// The error outcome of an n-tuple that does not hold.
Outcome refused_ntuple(const request::Error& e, const world::RobotApi& world);

nlohmann::json to_json(const Action& a);
nlohmann::json to_json(const Pending& p);
// {"objects": [{"name", "type", "color", "size", "x", "y", "yaw" (degrees)}, ...]}
nlohmann::json world_to_json(const std::vector<world::ObjectInfo>& objects);
// A phrase without words: {"kind", and each slot it has: referents by name, descriptors by
// their referent or type, places by relation, headings and numbers, nested "parts" and
// "because"}.
nlohmann::json to_json(const Phrase& p);
// The outcome record: reply, status, said (the phrases), ntuple, actions, world, and
// answer/pending when set.
nlohmann::json to_json(const Outcome& o);

}  // namespace construe::solver
