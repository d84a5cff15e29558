// Pieces the API's handlers share: reading a request's path, query and JSON body, and
// answering with JSON. Every refusal is a Response with a 4xx status and {"error": ...}.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "construe/serve/http.hpp"
#include "state.hpp"

namespace construe::serve::api {

struct Target {
  std::vector<std::string> segments;  // the path split at '/', percent-decoded
  std::map<std::string, std::string> query;
};
// nothing when the target is not a clean absolute path (a "..", a NUL, a bad escape).
std::optional<Target> parse_target(std::string_view target);

Response json_response(const nlohmann::json& j, unsigned status = 200);

// The body as a JSON object, or the 400/415 that says why not.
std::variant<nlohmann::json, Response> json_body(const Request& r);

// A string member of a request, bounded; a 400 when it is missing, not a string or too long.
std::variant<std::string, Response> string_member(const nlohmann::json& body, const char* name,
                                                  std::size_t max_bytes);

// The language a request names ("lang", default the first grammar's), or a 400.
std::variant<std::string, Response> lang_of(const State& w, const std::string& lang);

// Every request: the page's files, then the API's routes.
Response handle(State& w, const Request& r);

// Handlers by area (api_dialog.cpp, api_grammar.cpp); nothing when no route matched.
std::optional<Response> dialog_routes(State& w, const Request& r, const Target& t);
std::optional<Response> grammar_routes(State& w, const Request& r, const Target& t);

}  // namespace construe::serve::api
