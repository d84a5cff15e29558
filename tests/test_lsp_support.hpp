// Driving `ecgc lsp` as a process over stdio: a scripted session is framed into one input,
// the server's output is split back into messages. The process runs under a time limit
// (construe/process), so a server that hangs fails the test instead of stalling the suite.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "construe/process/process.hpp"
#include "support/files.hpp"

namespace lsp_test {

namespace fs = std::filesystem;
using nlohmann::json;

inline std::string ecgc_binary() {
  return std::string(CONSTRUE_BINARY_DIR) + "/bin/ecgc";
}

inline const fs::path kSource = fs::path(CONSTRUE_SOURCE_DIR);
inline const fs::path kCompRobots =
    fs::path(CONSTRUE_SHARED_DIR) / "ecg-grammars" / "compRobots.prefs";

struct Run {
  int status = -1;  // exit status; -1 when killed or not exited normally
  bool timed_out = false;
  std::string out, err;
};

// Runs `argv` with `input` on its stdin and `environment` set, collecting stdout and stderr,
// killed after `limit` seconds.
inline Run run_process(const std::vector<std::string>& argv, const std::string& input,
                       int limit = 60,
                       std::vector<std::pair<std::string, std::string>> environment = {}) {
  construe::process::Options options;
  options.input = input;
  options.timeout = std::chrono::seconds(limit);
  options.environment = std::move(environment);
  auto finished = construe::process::run(argv, options);
  Run r;
  if (!finished.has_value()) return r;
  r.status = finished.value().exit_code;
  r.timed_out = finished.value().timed_out;
  r.out = std::move(finished.value().out);
  r.err = std::move(finished.value().err);
  return r;
}

inline std::string frame(const json& message) {
  std::string body = message.dump();
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

// The messages of a server's output, in order; a malformed frame ends the list.
inline std::vector<json> messages(const std::string& out) {
  std::vector<json> result;
  std::size_t pos = 0;
  while (pos < out.size()) {
    std::size_t header_end = out.find("\r\n\r\n", pos);
    if (header_end == std::string::npos) break;
    std::string header = out.substr(pos, header_end - pos);
    std::size_t colon = header.find(':');
    if (colon == std::string::npos) break;
    std::size_t length = std::stoul(header.substr(colon + 1));
    result.push_back(json::parse(out.substr(header_end + 4, length)));
    pos = header_end + 4 + length;
  }
  return result;
}

inline std::string uri_of(const fs::path& p) {
  return "file://" + fs::weakly_canonical(p).string();
}

using test_support::slurp;

// 0-based line and character of the first `needle` after the first `anchor` in `text`, plus
// `shift` characters (ASCII text); line -1 when either is missing.
inline json position_of(const std::string& text, const std::string& anchor,
                        const std::string& needle, int shift = 0) {
  std::size_t from = text.find(anchor);
  std::size_t at = from == std::string::npos ? from : text.find(needle, from);
  if (at == std::string::npos) return {{"line", -1}, {"character", -1}};  // fails the checks
  std::size_t line_start = text.rfind('\n', at);
  line_start = line_start == std::string::npos ? 0 : line_start + 1;
  int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  return {{"line", line}, {"character", static_cast<int>(at - line_start) + shift}};
}

// A scripted client: requests get ids 1, 2, ...; the session ends with shutdown and exit.
class Script {
 public:
  int request(const std::string& method, json params) {
    int id = next_id_++;
    input_ += frame({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
    return id;
  }
  void notify(const std::string& method, json params) {
    input_ += frame({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
  }
  void raw(const std::string& bytes) { input_ += bytes; }
  int initialize(json options = json::object()) {
    int id = request("initialize", {{"processId", nullptr},
                                    {"rootUri", nullptr},
                                    {"capabilities", json::object()},
                                    {"initializationOptions", options}});
    notify("initialized", json::object());
    return id;
  }
  void open(const std::string& uri, const std::string& text) {
    notify(
        "textDocument/didOpen",
        {{"textDocument", {{"uri", uri}, {"languageId", "ecg"}, {"version", 1}, {"text", text}}}});
  }
  void change(const std::string& uri, int version, const std::string& text) {
    json document = {{"uri", uri}, {"version", version}};
    json changes = json::array({json{{"text", text}}});
    notify("textDocument/didChange", {{"textDocument", document}, {"contentChanges", changes}});
  }
  int at(const std::string& method, const std::string& uri, json position,
         json extra = json::object()) {
    json params = {{"textDocument", {{"uri", uri}}}, {"position", position}};
    params.update(extra);
    return request(method, params);
  }
  std::string finish() {
    request("shutdown", nullptr);
    notify("exit", nullptr);
    return input_;
  }
  const std::string& input() const { return input_; }

 private:
  std::string input_;
  int next_id_ = 1;
};

// The server's replies and notifications of one run.
struct Transcript {
  Run run;
  std::vector<json> all;

  const json* response(int id) const {
    for (const json& m : all) {
      if (m.contains("id") && m["id"] == id && !m.contains("method")) return &m;
    }
    return nullptr;
  }
  json result(int id) const {
    const json* r = response(id);
    return r && r->contains("result") ? (*r)["result"] : json();
  }
  // Every publishDiagnostics for `uri`, in order.
  std::vector<json> diagnostics(const std::string& uri) const {
    std::vector<json> out;
    for (const json& m : all) {
      if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri) {
        out.push_back(m["params"]["diagnostics"]);
      }
    }
    return out;
  }
  std::vector<std::string> logs() const {
    std::vector<std::string> out;
    for (const json& m : all) {
      if (m.value("method", "") == "window/logMessage") out.push_back(m["params"]["message"]);
    }
    return out;
  }
  bool logged(const std::string& part) const {
    for (const std::string& l : logs()) {
      if (l.find(part) != std::string::npos) return true;
    }
    return false;
  }
};

inline Transcript run_session(const std::string& input, int limit = 60) {
  Transcript t;
  t.run = run_process({ecgc_binary(), "lsp"}, input, limit);
  t.all = messages(t.run.out);
  return t;
}

}  // namespace lsp_test
