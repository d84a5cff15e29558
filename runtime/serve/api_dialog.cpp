// /api/analyze, /api/ntuple and /api/sessions/...: the language side on one sentence, and
// dialogs with the task's application, each session in its own state (for the robot, its
// own world).
#include "api_support.hpp"
#include "construe/analyzer/analysis_json.hpp"
#include "construe/dialog/understand.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace construe::serve::api {

using nlohmann::json;

namespace {

// The sentence and the table a one-sentence request works on.
struct SentenceRequest {
  std::string sentence;
  Snapshot grammar;
};

std::variant<SentenceRequest, Response> sentence_request(State& w, const Request& r) {
  auto body = json_body(r);
  if (auto* e = std::get_if<Response>(&body)) return *e;
  const json& j = std::get<json>(body);
  auto sentence = string_member(j, "sentence", w.config().limits.max_sentence_bytes);
  if (auto* e = std::get_if<Response>(&sentence)) return *e;
  auto lang = lang_of(w, j.value("lang", std::string()));
  if (auto* e = std::get_if<Response>(&lang)) return *e;
  return SentenceRequest{std::get<std::string>(sentence), *w.current(std::get<std::string>(lang))};
}

Response analyze(State& w, const Request& r) {
  auto req = sentence_request(w, r);
  if (auto* e = std::get_if<Response>(&req)) return *e;
  auto& s = std::get<SentenceRequest>(req);
  Analyzer analyzer(*s.grammar.table, w.config().analyzer);
  return json_response(analysis_json(*s.grammar.table, s.sentence, analyzer.analyze(s.sentence)));
}

Response ntuple(State& w, const Request& r) {
  auto req = sentence_request(w, r);
  if (auto* e = std::get_if<Response>(&req)) return *e;
  auto& s = std::get<SentenceRequest>(req);
  const Table& table = *s.grammar.table;
  auto specializer = Specializer::create(table);
  if (!specializer) return json_error(500, specializer.error().message);
  Analyzer analyzer(table, w.config().analyzer);
  Discourse discourse(table, specializer.value().task());
  return json_response(
      dialog::understand(analyzer, specializer.value(), discourse, s.sentence).ntuple);
}

Response create_session(State& w, const Request& r) {
  auto body = json_body(r);
  if (auto* e = std::get_if<Response>(&body)) return *e;
  const json& j = std::get<json>(body);
  auto lang = lang_of(w, j.value("lang", std::string()));
  if (auto* e = std::get_if<Response>(&lang)) return *e;
  json state;  // null: the task's starting state
  if (auto it = j.find("world"); it != j.end() && !it->is_null()) {
    if (it->dump().size() > w.config().limits.max_world_bytes)
      return json_error(413, "the world is too large");
    state = *it;
  }
  std::uint64_t seed = 1;
  if (auto it = j.find("seed"); it != j.end()) {
    if (!it->is_number_unsigned()) return json_error(400, "\"seed\" must be a whole number");
    seed = it->get<std::uint64_t>();
  }
  auto applications = w.config().task.open(state, seed);
  if (!applications) return json_error(422, applications.error().message);
  const auto grammar = *w.current(std::get<std::string>(lang));
  auto session =
      TaskSession::create(grammar.table, std::move(applications).value(), w.config().analyzer);
  if (!session) return json_error(422, session.error().message);
  auto slot = std::make_shared<SessionSlot>();
  slot->lang = std::get<std::string>(lang);
  slot->session = std::move(session).value();
  slot->generation = grammar.generation;
  std::lock_guard lock(w.mutex);
  if (w.sessions_.size() >= w.config().limits.max_sessions)
    return json_error(429, "too many sessions; delete one first");
  std::string id = w.new_session_id();
  w.sessions_.emplace(id, std::move(slot));
  return json_response({{"id", id}, {"lang", std::get<std::string>(lang)}}, 201);
}

std::shared_ptr<SessionSlot> find_session(State& w, const std::string& id) {
  std::lock_guard lock(w.mutex);
  auto it = w.sessions_.find(id);
  return it == w.sessions_.end() ? nullptr : it->second;
}

// A session whose grammar was rebuilt goes on with the new table, in the same world.
void catch_up(State& w, SessionSlot& slot) {
  auto now = w.current(slot.lang);
  if (!now || now->generation == slot.generation) return;
  if (slot.session->adopt(now->table)) slot.generation = now->generation;
}

Response say(State& w, const Request& r, SessionSlot& slot) {
  auto body = json_body(r);
  if (auto* e = std::get_if<Response>(&body)) return *e;
  auto utterance =
      string_member(std::get<json>(body), "utterance", w.config().limits.max_sentence_bytes);
  if (auto* e = std::get_if<Response>(&utterance)) return *e;
  std::lock_guard lock(slot.mutex);
  catch_up(w, slot);
  return json_response(slot.session->say(std::get<std::string>(utterance)).record);
}

Response session_route(State& w, const Request& r, const Target& t) {
  const std::string& id = t.segments[2];
  auto slot = find_session(w, id);
  if (!slot) return json_error(404, "no session '" + id.substr(0, 64) + "'");
  const std::string what = t.segments.size() > 3 ? t.segments[3] : "";
  const bool get = r.method == "GET", post = r.method == "POST";
  if (what.empty() && r.method == "DELETE") {
    std::lock_guard lock(w.mutex);
    w.sessions_.erase(id);
    return json_response({{"deleted", id}});
  }
  if (what == "say" && post && t.segments.size() == 4) return say(w, r, *slot);
  std::lock_guard lock(slot->mutex);
  if (what == "undo" && post && t.segments.size() == 4) {
    const bool undone = slot->session->undo();
    return json_response({{"undone", undone}, {"world", slot->session->state_json()}});
  }
  if (what == "world" && get && t.segments.size() == 4)
    return json_response(slot->session->state_json());
  if (what == "scene" && get && t.segments.size() == 4)
    return Response{200, "image/svg+xml", slot->session->scene()};
  if (what == "turns" && get && t.segments.size() == 5) {
    char* end = nullptr;
    const unsigned long n = std::strtoul(t.segments[4].c_str(), &end, 10);
    const TurnView* v = *end == '\0' ? slot->session->turn(n) : nullptr;
    if (!v) return json_error(404, "no turn " + t.segments[4].substr(0, 20) + " in this session");
    return json_response({{"record", v->record}, {"analysis", v->analysis}, {"scene", v->scene}});
  }
  if (what.empty() && get) {
    return json_response({{"id", id},
                          {"lang", slot->lang},
                          {"turns", slot->session->turns()},
                          {"generation", slot->generation}});
  }
  return json_error(t.segments.size() <= 4 ? 405 : 404,
                    "no such route: " + r.method + " " + r.target.substr(0, 200));
}

}  // namespace

std::optional<Response> dialog_routes(State& w, const Request& r, const Target& t) {
  const auto& s = t.segments;
  if (s.size() == 2 && (s[1] == "analyze" || s[1] == "ntuple")) {
    if (r.method != "POST") return json_error(405, "use POST with {\"sentence\": ...}");
    return s[1] == "analyze" ? analyze(w, r) : ntuple(w, r);
  }
  if (s.size() == 2 && s[1] == "sessions") {
    if (r.method == "POST") return create_session(w, r);
    if (r.method != "GET") return json_error(405, "use POST to start a session, GET to list them");
    std::lock_guard lock(w.mutex);
    json list = json::array();
    for (const auto& [id, slot] : w.sessions_)
      list.push_back({{"id", id}, {"lang", slot->lang}});
    return json_response({{"sessions", list}});
  }
  if (s.size() >= 3 && s[1] == "sessions") return session_route(w, r, t);
  return std::nullopt;
}

}  // namespace construe::serve::api
