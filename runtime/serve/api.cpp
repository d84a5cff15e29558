// The routes of `ecg serve` (docs/serve.md): the page and its files, then the JSON API.
#include <fstream>
#include <sstream>

#include "api_support.hpp"

namespace construe::serve {

namespace api {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<std::string> percent_decode(std::string_view s, bool plus_is_space) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%') {
      if (i + 2 >= s.size()) return std::nullopt;
      const int a = hex_digit(s[i + 1]), b = hex_digit(s[i + 2]);
      if (a < 0 || b < 0) return std::nullopt;
      out += static_cast<char>(a * 16 + b);
      i += 2;
    } else {
      out += plus_is_space && s[i] == '+' ? ' ' : s[i];
    }
  }
  if (out.find('\0') != std::string::npos) return std::nullopt;
  return out;
}

}  // namespace

std::optional<Target> parse_target(std::string_view target) {
  if (target.empty() || target.front() != '/') return std::nullopt;
  Target t;
  const auto q = target.find('?');
  std::string_view path = target.substr(0, q);
  if (q != std::string_view::npos) {
    std::string_view query = target.substr(q + 1);
    while (!query.empty()) {
      const auto amp = query.find('&');
      std::string_view pair = query.substr(0, amp);
      const auto eq = pair.find('=');
      auto key = percent_decode(pair.substr(0, eq), true);
      auto value = percent_decode(eq == std::string_view::npos ? "" : pair.substr(eq + 1), true);
      if (!key || !value) return std::nullopt;
      t.query[*key] = *value;
      query = amp == std::string_view::npos ? "" : query.substr(amp + 1);
    }
  }
  std::size_t at = 1;
  while (at <= path.size()) {
    const auto slash = path.find('/', at);
    std::string_view raw =
        path.substr(at, slash == std::string_view::npos ? path.npos : slash - at);
    auto seg = percent_decode(raw, false);
    if (!seg || *seg == ".." || *seg == "." || seg->find('/') != std::string::npos)
      return std::nullopt;
    if (!seg->empty()) t.segments.push_back(*seg);
    if (slash == std::string_view::npos) break;
    at = slash + 1;
  }
  return t;
}

Response json_response(const nlohmann::json& j, unsigned status) {
  return {status, "application/json",
          j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)};
}

std::variant<nlohmann::json, Response> json_body(const Request& r) {
  // Whatever the Content-Type says (curl -d sends a form type): the body must be JSON.
  if (r.body.empty()) return nlohmann::json::object();
  auto j = nlohmann::json::parse(r.body, nullptr, false);
  if (j.is_discarded()) return json_error(400, "the body is not valid JSON (UTF-8)");
  if (!j.is_object()) return json_error(400, "the body must be a JSON object");
  return j;
}

std::variant<std::string, Response> string_member(const nlohmann::json& body, const char* name,
                                                  std::size_t max_bytes) {
  auto it = body.find(name);
  if (it == body.end()) return json_error(400, std::string("missing \"") + name + "\"");
  if (!it->is_string()) return json_error(400, std::string("\"") + name + "\" must be a string");
  std::string s = it->get<std::string>();
  if (s.size() > max_bytes) {
    return json_error(413, std::string("\"") + name + "\" is longer than " +
                               std::to_string(max_bytes) + " bytes");
  }
  return s;
}

std::variant<std::string, Response> lang_of(const State& w, const std::string& lang) {
  if (lang.empty()) return w.config().grammars.front().lang;
  if (!w.current(lang)) return json_error(400, "no grammar is served for language '" + lang + "'");
  return lang;
}

namespace {

// The page's files: a fixed list, so no request names a file on disk.
std::optional<Response> asset(const State& w, const Target& t) {
  static const std::map<std::string, std::string> kTypes{
      {"index.html", "text/html; charset=utf-8"},
      {"app.js", "text/javascript; charset=utf-8"},
      {"graph.js", "text/javascript; charset=utf-8"},
      {"style.css", "text/css; charset=utf-8"}};
  const std::string name = t.segments.empty() ? "index.html" : t.segments.front();
  if (t.segments.size() > 1) return std::nullopt;
  auto it = kTypes.find(name);
  if (it == kTypes.end()) return std::nullopt;
  std::ifstream in(w.config().assets / name, std::ios::binary);
  if (!in) return json_error(500, "the page's file " + name + " is not installed");
  std::ostringstream text;
  text << in.rdbuf();
  return Response{200, it->second, text.str()};
}

}  // namespace

Response handle(State& w, const Request& request) {
  auto target = api::parse_target(request.target);
  if (!target) return json_error(400, "not a clean path: " + request.target.substr(0, 200));
  if (target->segments.empty() || target->segments.front() != "api") {
    if (request.method != "GET" && request.method != "HEAD")
      return json_error(405, "the page's files are read with GET");
    if (auto r = asset(w, *target)) return *r;
    return json_error(404, "no such page: " + request.target.substr(0, 200));
  }
  if (auto r = dialog_routes(w, request, *target)) return *r;
  if (auto r = grammar_routes(w, request, *target)) return *r;
  return json_error(404, "no such route: " + request.method + " " + request.target.substr(0, 200));
}

}  // namespace api

}  // namespace construe::serve
