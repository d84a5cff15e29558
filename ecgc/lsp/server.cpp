// The protocol side of `ecgc lsp`: the message loop, the lifecycle (initialize, shutdown,
// exit), open documents, finding a file's project, and publishing diagnostics. Every
// failure of a message is answered (an error response or a log message): nothing a client
// sends stops the server but `exit` or the end of its input.
#include "server.hpp"

#include <algorithm>
#include <filesystem>

#include "ecgc/source.hpp"
#include "session.hpp"
#include "transport.hpp"

namespace ecgc::lsp {
namespace {

namespace fs = std::filesystem;

// JSON-RPC and LSP error codes.
constexpr int kParseError = -32700;
constexpr int kInvalidRequest = -32600;
constexpr int kMethodNotFound = -32601;
constexpr int kInvalidParams = -32602;
constexpr int kServerNotInitialized = -32002;

struct Failure {
  int code;
  std::string message;
};

void respond(Session& s, const json& id, const json& result) {
  send(s, {{"jsonrpc", "2.0"}, {"id", id}, {"result", result}});
}

void respond_error(Session& s, const json& id, int code, const std::string& message) {
  send(s, {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

// ---- diagnostics -------------------------------------------------------------------------

json diagnostic_json(const Session& s, const LoadedProject& p, const LineMap& map,
                     const Diagnostic& d) {
  json j = {{"range", range_json(map, d.span.begin, d.span.end)},
            {"severity", d.severity == Severity::Error ? 1 : 2},
            {"code", check_name(d.check)},
            {"source", "ecgc"},
            {"message", d.message}};
  if (!d.notes.empty()) {
    json related = json::array();
    for (const Note& n : d.notes) {
      if (!n.span.file.valid()) continue;
      related.push_back({{"location", location_json(s, p, n.span)}, {"message", n.message}});
    }
    j["relatedInformation"] = related;
  }
  return j;
}

void publish(Session& s, std::size_t index) {
  const LoadedProject& p = *s.projects[index];
  std::map<std::uint32_t, std::vector<const Diagnostic*>> by_file;
  for (const Diagnostic& d : p.diags.items()) {
    if (d.span.file.valid()) by_file[d.span.file.value].push_back(&d);
  }
  std::set<std::string> now;
  for (const auto& [file, list] : by_file) {
    FileId id{file};
    LineMap map = line_map(s, p, id);
    json items = json::array();
    for (const Diagnostic* d : list) {
      if (items.size() == kMaxDiagnosticsPerFile) break;
      items.push_back(diagnostic_json(s, p, map, *d));
    }
    std::string uri = uri_from_path(normal_path(p.project.sources.path(id)));
    now.insert(uri);
    send(s, {{"jsonrpc", "2.0"},
             {"method", "textDocument/publishDiagnostics"},
             {"params", {{"uri", uri}, {"diagnostics", items}}}});
  }
  // Open documents always get their list, empty or not; files that had diagnostics get an
  // empty one when theirs are gone.
  std::set<std::string> cleared = s.published[index];
  for (const auto& [path, doc] : s.documents) {
    if (p.file(path).valid()) cleared.insert(uri_from_path(path));
  }
  for (const std::string& uri : cleared) {
    if (now.count(uri) != 0) continue;
    send(s, {{"jsonrpc", "2.0"},
             {"method", "textDocument/publishDiagnostics"},
             {"params", {{"uri", uri}, {"diagnostics", json::array()}}}});
  }
  s.published[index] = std::move(now);
}

// ---- documents ---------------------------------------------------------------------------

std::optional<std::string> document_path(const json& params) {
  const json& doc = params.at("textDocument");
  std::optional<std::string> path = path_from_uri(doc.at("uri").get<std::string>());
  if (!path) return std::nullopt;
  return normal_path(*path);
}

// Brings the project of `path` up to date with `text` and publishes its diagnostics.
void analyse(Session& s, const std::string& path, const std::string& text) {
  std::optional<std::size_t> index = project_for(s, path);
  if (!index) return;
  std::unique_ptr<LoadedProject>& p = s.projects[*index];
  update_file(p, path, text, open_texts(s));
  const Timing& t = p->last;
  log_message(s, 4,
              fs::path(path).filename().string() + ": parsed in " + std::to_string(t.parse_ms) +
                  " ms, resolved in " + std::to_string(t.resolve_ms) + " ms, indexed in " +
                  std::to_string(t.index_ms) + " ms (total " + std::to_string(t.total()) + " ms)");
  publish(s, *index);
}

void did_open(Session& s, const json& params) {
  std::optional<std::string> path = document_path(params);
  const json& doc = params.at("textDocument");
  std::string uri = doc.at("uri").get<std::string>();
  if (!path) {
    log_message(s, 2, "not a local file: " + uri);
    return;
  }
  std::string text = doc.at("text").get<std::string>();
  if (text.size() > kMaxDocumentBytes) {
    log_message(s, 2,
                uri + " is not analysed: " + std::to_string(text.size()) +
                    " bytes, over the limit of " + std::to_string(kMaxDocumentBytes));
    return;
  }
  s.documents[*path] = Document{uri, text, doc.value("version", std::int64_t{0})};
  analyse(s, *path, text);
}

// Applies one content change: the whole text, or a range replaced.
void apply_change(const Session& s, std::string& text, const json& change) {
  std::string replacement = change.at("text").get<std::string>();
  if (!change.contains("range")) {
    text = std::move(replacement);
    return;
  }
  LineMap map(text, s.encoding);
  const json& range = change.at("range");
  std::optional<Position> start = position_from_json(range.at("start"));
  std::optional<Position> end = position_from_json(range.at("end"));
  if (!start || !end) throw json::other_error::create(501, "bad range in a change", nullptr);
  std::uint32_t b = map.offset(*start), e = std::max(b, map.offset(*end));
  text.replace(b, e - b, replacement);
}

void did_change(Session& s, const json& params) {
  std::optional<std::string> path = document_path(params);
  if (!path) return;
  auto it = s.documents.find(*path);
  if (it == s.documents.end()) {
    log_message(s, 2, "a change to a document that is not open: " + *path);
    return;
  }
  std::string text = it->second.text;
  for (const json& change : params.at("contentChanges"))
    apply_change(s, text, change);
  if (text.size() > kMaxDocumentBytes) {
    log_message(s, 2,
                it->second.uri + ": the change is not analysed: " + std::to_string(text.size()) +
                    " bytes, over the limit");
    return;
  }
  it->second.text = text;
  it->second.version = params.at("textDocument").value("version", it->second.version);
  // A prefs file takes effect when saved: reloading a whole project per keystroke would
  // take seconds on the ICSI grammars.
  if (!path->ends_with(".prefs")) analyse(s, *path, text);
}

void did_save(Session& s, const json& params) {
  std::optional<std::string> path = document_path(params);
  if (!path) return;
  auto it = s.documents.find(*path);
  if (it != s.documents.end()) analyse(s, *path, it->second.text);
}

void did_close(Session& s, const json& params) {
  std::optional<std::string> path = document_path(params);
  if (!path) return;
  s.documents.erase(*path);
  // Unsaved changes are dropped: the project reads the file as it is on disk again.
  std::string text;
  if (read_file(*path, text)) analyse(s, *path, text);
}

void did_change_configuration(Session& s, const json& params) {
  const json settings = params.value("settings", json::object());
  const json ecg = settings.is_object() ? settings.value("ecg", json::object()) : json::object();
  if (ecg.is_object() && ecg.contains("prefs") && ecg["prefs"].is_string()) {
    s.configured_prefs = ecg["prefs"].get<std::string>();
    try_prefs(s, *s.configured_prefs);
  }
}

// ---- lifecycle ---------------------------------------------------------------------------

json initialize(Session& s, const json& params) {
  const json options = params.value("initializationOptions", json::object());
  if (options.is_object() && options.contains("prefs") && options["prefs"].is_string()) {
    s.configured_prefs = options["prefs"].get<std::string>();
  }
  const json caps = params.value("capabilities", json::object());
  if (caps.is_object() && caps.contains("general")) {
    const json encodings = caps["general"].value("positionEncodings", json::array());
    if (encodings.is_array() &&
        std::find(encodings.begin(), encodings.end(), "utf-8") != encodings.end()) {
      s.encoding = Encoding::Utf8;
    }
  }
  s.initialized = true;
  if (s.configured_prefs) try_prefs(s, *s.configured_prefs);
  return {{"capabilities",
           {{"positionEncoding", s.encoding == Encoding::Utf8 ? "utf-8" : "utf-16"},
            {"textDocumentSync",
             {{"openClose", true}, {"change", 1}, {"save", {{"includeText", false}}}}},
            {"definitionProvider", true},
            {"referencesProvider", true},
            {"hoverProvider", true},
            {"completionProvider", {{"triggerCharacters", {".", "@", ":", " "}}}},
            {"documentSymbolProvider", true},
            {"workspaceSymbolProvider", true},
            {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}}}},
          {"serverInfo", {{"name", "ecgc"}, {"version", "1"}}}};
}

using Handler = json (*)(Session&, const json&);

Handler request_handler(const std::string& method) {
  static const std::map<std::string, Handler, std::less<>> kHandlers{
      {"textDocument/definition", definition},
      {"textDocument/references", references},
      {"textDocument/hover", hover},
      {"textDocument/completion", completion},
      {"textDocument/documentSymbol", document_symbols},
      {"textDocument/codeAction", code_actions},
      {"workspace/symbol", workspace_symbols},
  };
  auto it = kHandlers.find(method);
  return it == kHandlers.end() ? nullptr : it->second;
}

void notification(Session& s, const std::string& method, const json& params) {
  if (method == "textDocument/didOpen") return did_open(s, params);
  if (method == "textDocument/didChange") return did_change(s, params);
  if (method == "textDocument/didSave") return did_save(s, params);
  if (method == "textDocument/didClose") return did_close(s, params);
  if (method == "workspace/didChangeConfiguration") return did_change_configuration(s, params);
  if (method == "initialized" || method.starts_with("$/")) return;
  log_message(s, 4, "ignored notification " + method);
}

std::optional<Failure> request(Session& s, const json& id, const std::string& method,
                               const json& params) {
  if (method == "initialize") {
    respond(s, id, initialize(s, params));
    return std::nullopt;
  }
  if (!s.initialized) return Failure{kServerNotInitialized, "initialize first"};
  if (s.shut_down) return Failure{kInvalidRequest, "the server is shut down: only exit is left"};
  if (method == "shutdown") {
    s.shut_down = true;
    respond(s, id, nullptr);
    return std::nullopt;
  }
  Handler h = request_handler(method);
  if (!h) return Failure{kMethodNotFound, "no method " + method};
  respond(s, id, h(s, params));
  return std::nullopt;
}

// Handles one message; true when it was `exit`.
bool handle(Session& s, const std::string& body) {
  if (nests_deeper_than(body, kMaxNesting)) {
    respond_error(s, nullptr, kInvalidRequest,
                  "the message nests deeper than " + std::to_string(kMaxNesting) + " levels");
    return false;
  }
  json message = json::parse(body, nullptr, false);
  if (message.is_discarded()) {
    respond_error(s, nullptr, kParseError, "the message is not JSON");
    return false;
  }
  json id = message.is_object() && message.contains("id") ? message["id"] : json();
  bool valid_id = id.is_null() || id.is_string() || id.is_number_integer();
  if (!message.is_object() || !message.contains("method") || !message["method"].is_string() ||
      !valid_id) {
    // Responses to requests we never send are ignored; anything else is refused.
    if (!message.is_object() || !(message.contains("result") || message.contains("error"))) {
      respond_error(s, valid_id ? id : json(), kInvalidRequest, "not a JSON-RPC request");
    }
    return false;
  }
  std::string method = message["method"].get<std::string>();
  const json params = message.value("params", json::object());
  bool is_request = message.contains("id");
  if (method == "exit") return true;
  try {
    if (is_request) {
      if (auto failure = request(s, id, method, params)) {
        respond_error(s, id, failure->code, failure->message);
      }
    } else if (s.initialized) {
      notification(s, method, params);
    }
  } catch (const json::exception& e) {
    if (is_request) {
      respond_error(s, id, kInvalidParams, std::string("bad parameters: ") + e.what());
    } else {
      log_message(s, 1, method + ": bad parameters: " + e.what());
    }
  }
  return false;
}

}  // namespace

void send(Session& s, const json& message) {
  write_message(s.out, message);
}

void log_message(Session& s, int type, const std::string& text) {
  send(s, {{"jsonrpc", "2.0"},
           {"method", "window/logMessage"},
           {"params", {{"type", type}, {"message", text}}}});
}

int serve(std::istream& in, std::ostream& out, std::ostream& log) {
  Session s{out, log};
  while (true) {
    Incoming m = read_message(in);
    if (!m.problem.empty()) {
      log << "ecgc lsp: " << m.problem << '\n';
      if (m.status != Incoming::Status::End) log_message(s, 2, m.problem);
    }
    if (m.status == Incoming::Status::End) break;
    if (m.status == Incoming::Status::Skipped) continue;
    if (handle(s, m.body)) return s.shut_down ? 0 : 1;
  }
  log << "ecgc lsp: the input ended without an exit notification\n";
  return 1;
}

}  // namespace ecgc::lsp
