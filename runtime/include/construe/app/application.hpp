// What a task gives the dialog engine (runtime/dialog): an application carries out the typed
// requests the language front end makes, in its own state, and says what happened as
// phrases without words; the engine words them, keeps the discourse, the undo states and
// the transcript. The engine knows nothing of what the task's objects are: it asks the
// application which objects a description fits, and shows the application's own views of
// its state (JSON, a text table, an SVG picture, the banner's lines). The box world
// (apps/robot) is one application. docs/architecture.md describes the stage.
#pragma once

#include <any>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/reply/reply.hpp"
#include "construe/request/request.hpp"
#include "construe/result.hpp"
#include "construe/solver/phrase.hpp"
#include "construe/solver/solver.hpp"
#include "construe/specializer/discourse.hpp"

namespace construe::app {

// What there is to say, without words. The type is still the solver's (the reply stage
// words it and its slots name the box world's places and headings); a task uses the kinds
// and slots that fit it.
using Phrase = solver::Phrase;

// isa(sub, super) over the grammar's ontology: is every `sub` a `super`? Reflexive.
using TypeOracle = std::function<bool(std::string_view sub, std::string_view super)>;

// A turn's status, an open clarification and a descriptor found to be one object are the
// solver's types too, as Phrase is: one definition, which a task fills for its own objects.
using Status = solver::Status;
using Pending = solver::Pending;
using Grounding = solver::Grounding;
using solver::phrase;
using solver::to_string;

struct Outcome {
  Status status = Status::error;
  std::vector<Phrase> said;  // one phrase a sentence; the engine words them into `reply`
  std::string reply;
  nlohmann::json answer;           // questions: {"value": true}, {"objects": [...]}, ...
  std::optional<Pending> pending;  // status clarify
  // The request acted on when it is not the one given (a clarification's answer completes
  // the pending one), as n-tuple JSON; null otherwise.
  nlohmann::json ntuple;
  std::vector<Grounding> grounded;  // in the order they were found
  std::string actor;                // who carried the request out, "" none
  // The task's own fields of the turn's record (the robot: "actions" and "world").
  nlohmann::json details = nlohmann::json::object();
};

// The record of an outcome: reply, status, said, ntuple, answer and pending when set, and
// the task's details.
nlohmann::json to_json(const Outcome& o);

// The whole state of a task at one moment, for undo; only the application that made it
// reads it.
struct Snapshot {
  std::any state;
};

// Texts around a picture of the state, in the dialog's language.
struct PictureText {
  std::string title;    // above it, e.g. "3 · Robot1, push the blue box East!"
  std::string caption;  // below it, e.g. the reply
};

class Application {
 public:
  virtual ~Application() = default;

  // The task's name, as `--task` takes it ("robot").
  virtual std::string_view task() const = 0;

  // Carries out one request. A request of kind "fragment" answers the pending
  // clarification, if there is one. A refused request leaves the state as it was.
  virtual Outcome carry_out(const request::Request& request, const TypeOracle& isa) = 0;
  // The outcome of an n-tuple that breaks the request contract.
  virtual Outcome refused_ntuple(const request::Error& e) const = 0;
  // Which objects a description fits, over the state as it is at each call; the query
  // must not outlive the application.
  virtual ReferenceQuery reference_query(const TypeOracle& isa) const = 0;

  virtual Snapshot snapshot() const = 0;
  virtual void restore(const Snapshot& s) = 0;
  // A new turn starts (a task that records what happens during a turn starts afresh).
  virtual void begin_turn() {}

  // The whole state as JSON (`ecg serve`'s /world; the robot: its objects, room and clock).
  virtual nlohmann::json state_json() const = 0;
  // One row per object under headings, in the words of `words` (`:world` in chat).
  virtual std::string state_table(const reply::Replies& words) const = 0;
  // A picture of the state now, with what happened during the last turn, as SVG.
  virtual std::string picture(const reply::Replies& words, const PictureText& text) const = 0;
  // The objects as the chat's banner lists them, one line each.
  virtual std::vector<std::string> banner_lines(const reply::Replies& words) const = 0;
  // Who speaks a turn's reply ("" nobody): `ntuple` is the request acted on.
  virtual std::string speaker(const Outcome& o, const nlohmann::json& ntuple) const = 0;
};

// A fresh application in the task's starting state (its state file loaded).
using Factory = std::function<Result<std::unique_ptr<Application>, Error>()>;

}  // namespace construe::app
