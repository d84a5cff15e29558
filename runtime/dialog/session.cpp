#include "construe/dialog/session.hpp"

#include <chrono>
#include <unordered_map>

#include "construe/dialog/understand.hpp"
#include "construe/reply/reply.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace construe::dialog {

using nlohmann::json;

namespace {

double micros_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::string> words_at(const AnalysisResult& r,
                                  const std::vector<std::uint32_t>& positions) {
  std::vector<std::string> words;
  for (std::uint32_t i : positions)
    words.push_back(r.tokens[i].text);
  return words;
}

app::Phrase with_detail(outcome::Kind k, std::string detail) {
  app::Phrase p = app::phrase(k);
  p.detail = std::move(detail);
  return p;
}

// What to say of an utterance the language side could not turn into a request.
app::Phrase not_understood(const AnalysisResult& r, std::string_view input) {
  using K = outcome::Kind;
  if (input.find_first_not_of(" \t\r\n") == std::string_view::npos)
    return app::phrase(K::say_something);
  if (!r.error.empty() && r.tokens.empty()) return with_detail(K::unreadable, r.error);
  // A search cut short by a limit: the sentence may well be fine, so say what happened.
  if (!r.ok && r.stopped_by == "timeout") return app::phrase(K::out_of_time);
  if (!r.ok && !r.stopped_by.empty()) return with_detail(K::limit_stopped, r.stopped_by);
  if (!r.unknown_words.empty()) {
    app::Phrase p = app::phrase(r.unknown_words.size() > 1 ? K::unknown_words : K::unknown_word);
    p.names = words_at(r, r.unknown_words);
    return p;
  }
  if (!r.error.empty() && !r.uncovered) return with_detail(K::analysis_failed, r.error);
  if (r.partial && !r.left_out.empty()) {
    app::Phrase p = app::phrase(K::understood_part);
    p.names = words_at(r, r.left_out);
    return p;
  }
  return app::phrase(K::not_understood);
}

}  // namespace

app::TypeOracle make_oracle(const Table& t) {
  auto names = std::make_shared<std::unordered_map<std::string, TypeId>>();
  const format::LatticeRecord& l = t.lattice(format::Lattice::Ontology);
  for (TypeId id = l.first_type; id < l.first_type + l.count; ++id) {
    names->emplace(std::string(t.type_name(id)), id);
  }
  return [&t, names](std::string_view sub, std::string_view super) {
    if (sub == super) return true;
    auto a = names->find(std::string(sub)), b = names->find(std::string(super));
    if (a != names->end() && b != names->end()) return t.subtype(a->second, b->second);
    return false;  // a name the ontology lacks is only itself
  };
}

namespace {

// A turn reads the best analysis's SemSpec only (understand, explain, the transcript).
AnalyzerOptions best_meaning_only(AnalyzerOptions o) {
  o.semspecs = 1;
  return o;
}

}  // namespace

struct Session::State {
  State(const Table& t, std::unique_ptr<app::Application> a, Options o, Specializer s)
      : table(t),
        application(std::move(a)),
        options(o),
        analyzer(t, best_meaning_only(o.analyzer)),
        specializer(std::move(s)),
        discourse(t, specializer.task()),
        oracle(make_oracle(t)),
        replies(reply::load_replies(t)) {}
  const Table& table;
  std::unique_ptr<app::Application> application;
  Options options;
  Analyzer analyzer;
  Specializer specializer;
  Discourse discourse;
  app::TypeOracle oracle;
  reply::Replies replies;
  std::vector<app::Snapshot> undo;
};

Session::Session(std::unique_ptr<State> s) : state_(std::move(s)) {}
Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

Result<Session, Error> Session::create(const Table& table,
                                       std::unique_ptr<app::Application> application,
                                       Options options) {
  if (!application) return Error{"a dialog needs an application"};
  auto specializer = Specializer::create(table);
  if (!specializer) return specializer.error();
  auto state = std::make_unique<State>(table, std::move(application), options,
                                       std::move(specializer).value());
  return Session(std::move(state));
}

app::Application& Session::application() {
  return *state_->application;
}
const app::Application& Session::application() const {
  return *state_->application;
}
const Table& Session::table() const {
  return state_->table;
}
const app::TypeOracle& Session::type_oracle() const {
  return state_->oracle;
}
const reply::Replies& Session::replies() const {
  return state_->replies;
}

Turn Session::say(std::string_view utterance) {
  State& s = *state_;
  Turn turn;
  turn.input = std::string(utterance);
  app::Application& a = *s.application;
  a.begin_turn();
  const ReferenceQuery refs = a.reference_query(s.oracle);
  Understood u = understand(s.analyzer, s.specializer, s.discourse, utterance, &refs);
  turn.analysis = std::move(u.analysis);
  turn.ntuple = std::move(u.ntuple);
  turn.analysis_us = u.analysis_us;
  turn.specialization_us = u.specialization_us;
  auto t2 = std::chrono::steady_clock::now();
  app::Snapshot before = a.snapshot();
  turn.outcome =
      u.request ? a.carry_out(u.request.value(), s.oracle) : a.refused_ntuple(u.request.error());
  const auto is = [&u](request::PredicateType t) {
    return u.request && u.request.value().type == t;
  };
  // What the language side did not understand the engine refuses in its own words, whatever
  // the application made of it (it was told, so that it can drop an open question).
  if (is(request::PredicateType::not_understood)) {
    turn.outcome.status = app::Status::error;
    turn.outcome.said = {not_understood(turn.analysis, utterance)};
  }
  turn.outcome.reply = reply::render(s.replies, turn.outcome.said);
  if (turn.outcome.status == app::Status::done) {
    s.undo.push_back(std::move(before));
    if (s.undo.size() > s.options.undo_depth) s.undo.erase(s.undo.begin());
  }
  // A clarification answered by the application completes the pending request: its
  // descriptors become referents for what follows.
  if (is(request::PredicateType::fragment) && turn.outcome.ntuple.is_object()) {
    s.discourse.remember(turn.outcome.ntuple);
  }
  for (const app::Grounding& g : turn.outcome.grounded)
    s.discourse.ground(g.pointer, g.object);
  turn.solving_us = micros_since(t2);
  return turn;
}

bool Session::undo() {
  State& s = *state_;
  if (s.undo.empty()) return false;
  s.application->restore(s.undo.back());
  s.undo.pop_back();
  return true;
}

json Turn::record() const {
  json j = app::to_json(outcome);
  j["input"] = input;
  j["ntuple"] = outcome.ntuple.is_object() ? outcome.ntuple : ntuple;
  json a{{"ok", analysis.ok}, {"partial", analysis.partial}};
  if (!analysis.analyses.empty()) a["cost"] = analysis.analyses.front().cost;
  if (!analysis.unknown_words.empty()) a["unknown_words"] = unknown_word_messages(analysis);
  if (!analysis.error.empty()) a["error"] = analysis.error;
  if (!analysis.stopped_by.empty()) a["stopped_by"] = analysis.stopped_by;
  j["analysis"] = std::move(a);
  return j;
}

}  // namespace construe::dialog
