#include "construe/dialog/session.hpp"

#include <chrono>
#include <unordered_map>

#include "construe/solver/reference_query.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace construe::dialog {

using nlohmann::json;

namespace {

double micros_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

// The ontology of the table by name, for the solver's subtype questions.
solver::TypeOracle make_oracle(const Table& t) {
  auto names = std::make_shared<std::unordered_map<std::string, TypeId>>();
  const format::LatticeRecord& l = t.lattice(format::Lattice::Ontology);
  for (TypeId id = l.first_type; id < l.first_type + l.count; ++id) {
    names->emplace(std::string(t.type_name(id)), id);
  }
  return [&t, names](std::string_view sub, std::string_view super) {
    if (sub == super) return true;
    auto a = names->find(std::string(sub)), b = names->find(std::string(super));
    if (a != names->end() && b != names->end()) return t.subtype(a->second, b->second);
    return solver::default_isa(sub, super);
  };
}

// 'a', 'b' and 'c': the words at the given token positions.
std::string quoted_words(const AnalysisResult& r, const std::vector<std::uint32_t>& positions) {
  std::string words;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (i > 0) words += i + 1 == positions.size() ? " and " : ", ";
    words += "'" + r.tokens[positions[i]].text + "'";
  }
  return words;
}

// The reply for an utterance the language side could not turn into a request.
std::string not_understood_reply(const AnalysisResult& r, std::string_view input) {
  if (input.find_first_not_of(" \t\r\n") == std::string_view::npos) return "Please say something.";
  if (!r.error.empty() && r.tokens.empty()) return "Sorry, I cannot read that: " + r.error + ".";
  if (!r.unknown_words.empty()) {
    return "Sorry, I don't know the word" + std::string(r.unknown_words.size() > 1 ? "s " : " ") +
           quoted_words(r, r.unknown_words) + ".";
  }
  if (!r.error.empty()) return "Sorry, I could not understand that: " + r.error + ".";
  if (r.partial && !r.left_out.empty()) {
    return "Sorry, I understood only parts of that: I could not fit " +
           quoted_words(r, r.left_out) + " in with the rest.";
  }
  return "Sorry, I did not understand that.";
}

}  // namespace

struct Session::State {
  State(const Table& t, std::unique_ptr<world::RobotApi> w, Options o)
      : table(t),
        world(std::move(w)),
        options(o),
        analyzer(t, o.analyzer),
        discourse(t),
        oracle(make_oracle(t)),
        solver_session(o.seed) {}
  const Table& table;
  std::unique_ptr<world::RobotApi> world;
  Options options;
  Analyzer analyzer;
  std::optional<Specializer> specializer;
  Discourse discourse;
  solver::TypeOracle oracle;
  solver::Session solver_session;
  std::vector<world::Snapshot> undo;
};

Session::Session(std::unique_ptr<State> s) : state_(std::move(s)) {}
Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

Result<Session, Error> Session::create(const Table& table, std::unique_ptr<world::RobotApi> world,
                                       Options options) {
  if (!world) return Error{"a dialog needs a world"};
  auto specializer = Specializer::create(table);
  if (!specializer) return specializer.error();
  auto state = std::make_unique<State>(table, std::move(world), options);
  state->specializer = std::move(specializer).value();
  return Session(std::move(state));
}

world::RobotApi& Session::world() {
  return *state_->world;
}
const Table& Session::table() const {
  return state_->table;
}
const solver::TypeOracle& Session::type_oracle() const {
  return state_->oracle;
}

Turn Session::say(std::string_view utterance) {
  State& s = *state_;
  Turn turn;
  turn.input = std::string(utterance);
  auto t0 = std::chrono::steady_clock::now();
  turn.analysis = s.analyzer.analyze(utterance);
  turn.analysis_us = micros_since(t0);
  auto t1 = std::chrono::steady_clock::now();
  if (turn.analysis.ok && !turn.analysis.analyses.empty()) {
    ReferenceQuery refs = solver::make_reference_query(*s.world, s.oracle);
    turn.ntuple = s.discourse.resolve(
        s.specializer->specialize(turn.analysis.analyses.front().semspec, utterance), &refs);
  } else {
    std::vector<std::string> missing = unknown_word_messages(turn.analysis);
    if (missing.empty()) missing.emplace_back("a complete analysis of the utterance");
    turn.ntuple = Specializer::not_understood(utterance, std::move(missing));
  }
  turn.specialization_us = micros_since(t1);
  auto t2 = std::chrono::steady_clock::now();
  world::Snapshot before = s.world->snapshot();
  turn.outcome = solver::solve(turn.ntuple, *s.world, s.solver_session, s.oracle);
  if (turn.ntuple.value("predicate_type", "") == "not_understood") {
    turn.outcome.reply = not_understood_reply(turn.analysis, utterance);
  }
  if (turn.outcome.status == solver::Status::done) {
    s.undo.push_back(std::move(before));
    if (s.undo.size() > s.options.undo_depth) s.undo.erase(s.undo.begin());
  }
  // A clarification answered through the solver completes the pending request: its
  // descriptors become referents for what follows.
  if (turn.ntuple.value("predicate_type", "") == "fragment" && turn.outcome.ntuple.is_object()) {
    s.discourse.remember(turn.outcome.ntuple);
  }
  for (const solver::Grounding& g : turn.outcome.grounded)
    s.discourse.ground(g.pointer, g.object);
  turn.solving_us = micros_since(t2);
  return turn;
}

bool Session::undo() {
  State& s = *state_;
  if (s.undo.empty()) return false;
  s.world->restore(s.undo.back());
  s.undo.pop_back();
  return true;
}

json Turn::record() const {
  json j = solver::to_json(outcome);
  j["input"] = input;
  j["ntuple"] = outcome.ntuple.is_object() ? outcome.ntuple : ntuple;
  json a{{"ok", analysis.ok}, {"partial", analysis.partial}};
  if (!analysis.analyses.empty()) a["cost"] = analysis.analyses.front().cost;
  if (!analysis.unknown_words.empty()) a["unknown_words"] = unknown_word_messages(analysis);
  if (!analysis.error.empty()) a["error"] = analysis.error;
  j["analysis"] = std::move(a);
  return j;
}

}  // namespace construe::dialog
