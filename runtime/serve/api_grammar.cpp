// /api/status, /api/grammar..., /api/corpus... and /api/coverage: the grammar engineer's
// side of the workbench.
#include <fstream>
#include <sstream>

#include "api_support.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/coverage/coverage.hpp"

namespace construe::serve::api {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxSourceBytes = 4 * 1024 * 1024;

json build_json(const Grammar& g) {
  return {{"ok", g.build.ok},
          {"message", g.build.message},
          {"errors", g.build.errors},
          {"warnings", g.build.warnings},
          {"milliseconds", g.build.milliseconds},
          // A failed rebuild leaves the last good table in service.
          {"serving_last_good", !g.build.ok && g.table != nullptr}};
}

json grammar_summary(const Grammar& g) {
  return {{"lang", g.spec.lang},        {"prefs", g.spec.prefs.string()},
          {"generation", g.generation}, {"watched", !g.spec.prefs.empty()},
          {"build", build_json(g)},     {"corpus", g.corpus->status(false)}};
}

Response status(State& w) {
  std::lock_guard lock(w.mutex);
  json grammars = json::array();
  for (const GrammarSpec& spec : w.config().grammars)
    grammars.push_back(grammar_summary(w.grammars_.at(spec.lang)));
  return json_response({{"grammars", grammars}, {"sessions", w.sessions_.size()}});
}

std::string construction_kind(std::uint32_t flags) {
  if (flags & format::kGeneral) return "general";
  if (flags & format::kMorph) return "morph";
  if (flags & format::kLexical) return "lexical";
  return "phrasal";
}

json types_json(const Grammar& g, format::Lattice lattice) {
  const Table& t = *g.table;
  const format::LatticeRecord& l = t.lattice(lattice);
  json out = json::array();
  for (TypeId id = l.first_type; id < l.first_type + l.count; ++id) {
    const std::string name(t.type_name(id));
    json parents = json::array();
    for (std::uint32_t p : t.parents(id))
      parents.push_back(std::string(t.type_name(p)));
    json e{{"name", name}, {"parents", parents}};
    if (lattice == format::Lattice::Construction)
      e["kind"] = construction_kind(t.construction(t.construction_of(id)).flags);
    if (auto it = g.definitions.find(name); it != g.definitions.end())
      e["location"] = {
          {"file", it->second.file}, {"line", it->second.line}, {"column", it->second.column}};
    out.push_back(std::move(e));
  }
  return out;
}

json files_json(const Grammar& g) {
  json files = json::array();
  for (const fs::path& f : g.files)
    files.push_back(f.string());
  return files;
}

// The grammar a request names; the caller holds the workbench's lock.
const Grammar* grammar_of(State& w, const Target& t, Response& refusal) {
  auto q = t.query.find("lang");
  const std::string lang =
      q == t.query.end() || q->second.empty() ? w.config().grammars.front().lang : q->second;
  auto it = w.grammars_.find(lang);
  if (it == w.grammars_.end()) {
    refusal = json_error(400, "no grammar is served for language '" + lang.substr(0, 40) + "'");
    return nullptr;
  }
  return &it->second;
}

Response browse(State& w, const Target& t) {
  std::lock_guard lock(w.mutex);
  Response refusal;
  const Grammar* g = grammar_of(w, t, refusal);
  if (!g) return refusal;
  json j = grammar_summary(*g);
  j["files"] = files_json(*g);
  j["constructions"] = types_json(*g, format::Lattice::Construction);
  j["schemas"] = types_json(*g, format::Lattice::Schema);
  j["ontology"] = types_json(*g, format::Lattice::Ontology);
  return json_response(j);
}

Response diagnostics(State& w, const Target& t) {
  std::lock_guard lock(w.mutex);
  Response refusal;
  const Grammar* g = grammar_of(w, t, refusal);
  if (!g) return refusal;
  return json_response(
      {{"lang", g->spec.lang}, {"build", build_json(*g)}, {"diagnostics", g->build.diagnostics}});
}

// A file of the served grammar with its diagnostics; any other path is refused, whatever
// it looks like (relative, with "..", a link out of the grammar).
Response source(State& w, const Target& t) {
  std::lock_guard lock(w.mutex);
  Response refusal;
  const Grammar* g = grammar_of(w, t, refusal);
  if (!g) return refusal;
  auto file = t.query.find("file");
  if (file == t.query.end()) return json_error(400, "give the file: ?file=PATH");
  std::error_code ec;
  const fs::path asked = fs::weakly_canonical(fs::path(file->second), ec);
  const bool ours = !ec && std::find(g->files.begin(), g->files.end(), asked) != g->files.end();
  if (!ours)
    return json_error(403, "not a file of the served grammar: " + file->second.substr(0, 200));
  std::ifstream in(asked, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) return json_error(404, "cannot read " + asked.string());
  std::string body = text.str();
  if (body.size() > kMaxSourceBytes) body.resize(kMaxSourceBytes);
  json diags = json::array();
  for (const json& d : g->build.diagnostics) {
    std::error_code dec;
    if (fs::weakly_canonical(fs::path(d.value("file", "")), dec) == asked) diags.push_back(d);
  }
  return json_response({{"file", asked.string()}, {"text", body}, {"diagnostics", diags}});
}

Response corpus(State& w, const Request& r, const Target& t) {
  std::string lang_name = t.query.count("lang") ? t.query.at("lang") : "";
  if (r.method == "POST") {
    auto body = json_body(r);
    if (auto* e = std::get_if<Response>(&body)) return *e;
    lang_name = std::get<json>(body).value("lang", lang_name);
  }
  auto lang = lang_of(w, lang_name);
  if (auto* e = std::get_if<Response>(&lang)) return *e;
  std::lock_guard lock(w.mutex);
  Grammar& g = w.grammars_.at(std::get<std::string>(lang));
  if (!g.corpus->available()) return json_error(404, "no corpus is served for this grammar");
  if (r.method == "GET") return json_response(g.corpus->status(true));
  if (r.method != "POST") return json_error(405, "GET the results, POST to start a run");
  const bool started = g.corpus->start(g.table, g.generation, "asked");
  json j = g.corpus->status(false);
  j["started"] = started;
  return json_response(j, started ? 202 : 409);
}

json uses_json(const std::vector<coverage::Use>& uses) {
  const coverage::Counts c = coverage::counts(uses);
  json dead = json::array();
  for (const coverage::Use& u : uses)
    if (u.count == 0) dead.push_back({{"name", u.name}, {"kind", u.kind}});
  return {{"used", c.used}, {"total", c.total}, {"dead", dead}};
}

Response coverage_of(State& w, const Target& t) {
  std::shared_ptr<const Table> table;
  std::string corpus;
  {
    std::lock_guard lock(w.mutex);
    Response refusal;
    const Grammar* g = grammar_of(w, t, refusal);
    if (!g) return refusal;
    table = g->table;
    corpus = g->corpus->corpus();
  }
  std::vector<coverage::Input> inputs = coverage::examples(*table);
  if (!corpus.empty()) {
    auto c = corpus::read_corpus(corpus);
    if (!c) return json_error(500, c.error().message);
    for (const corpus::Item& item : c.value().items)
      for (const corpus::Turn& turn : item.turns)
        inputs.push_back({turn.utterance, item.file + ":" + std::to_string(turn.line)});
  }
  const coverage::Report report = coverage::measure(*table, inputs, w.config().analyzer);
  json sentences = json::array();
  std::size_t complete = 0;
  for (const coverage::Sentence& s : report.sentences) {
    if (s.kind == "complete") {
      ++complete;
      continue;
    }
    sentences.push_back({{"text", s.text},
                         {"source", s.source},
                         {"kind", s.kind},
                         {"uncovered", s.uncovered},
                         {"unknown", s.unknown},
                         {"error", s.error}});
  }
  return json_response({{"sentences", report.sentences.size()},
                        {"complete", complete},
                        {"not_complete", sentences},
                        {"constructions", uses_json(report.constructions)},
                        {"schemas", uses_json(report.schemas)},
                        {"tokens", uses_json(report.tokens)},
                        {"forms", uses_json(report.forms)}});
}

}  // namespace

std::optional<Response> grammar_routes(State& w, const Request& r, const Target& t) {
  const auto& s = t.segments;
  const bool get = r.method == "GET";
  if (s.size() == 2 && s[1] == "status") return get ? status(w) : json_error(405, "use GET");
  if (s.size() >= 2 && s[1] == "grammar") {
    if (!get) return json_error(405, "use GET");
    if (s.size() == 2) return browse(w, t);
    if (s.size() == 3 && s[2] == "source") return source(w, t);
    if (s.size() == 3 && s[2] == "diagnostics") return diagnostics(w, t);
    return std::nullopt;
  }
  if (s.size() == 2 && s[1] == "corpus") return corpus(w, r, t);
  if (s.size() == 2 && s[1] == "coverage")
    return get ? coverage_of(w, t) : json_error(405, "use GET");
  return std::nullopt;
}

}  // namespace construe::serve::api
