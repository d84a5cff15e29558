#include "construe/solver/run_loop.hpp"

#include <sstream>

#include "construe/world/located_json.hpp"

namespace construe::solver {

using nlohmann::json;

void run_ntuples(const std::vector<json>& ntuples, const request::Units& units,
                 world::RobotApi& world, Session& session, const std::function<void(Outcome)>& emit,
                 const TypeOracle& isa) {
  for (const json& n : ntuples)
    emit(solve(n, units, world, session, isa));
}

namespace {

world::Result<std::vector<json>, NtupleTextError> parse_lines(std::string_view text) {
  std::vector<json> out;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto parsed = world::parse_located_json(line);
    if (!parsed) {
      return world::failure(NtupleTextError{number, "not valid JSON: " + parsed.error().message});
    }
    if (!parsed.value().value.is_object())
      return world::failure(NtupleTextError{number, "an n-tuple is a JSON object"});
    out.push_back(parsed.value().value);
  }
  return out;
}

}  // namespace

world::Result<std::vector<json>, NtupleTextError> parse_ntuple_text(std::string_view text) {
  auto whole = world::parse_located_json(text);
  if (!whole) {
    // Not one JSON value: perhaps JSON lines.
    auto lines = parse_lines(text);
    if (lines) return lines;
    return world::failure(
        NtupleTextError{whole.error().line, "not valid JSON: " + whole.error().message});
  }
  const json& v = whole.value().value;
  if (v.is_object()) return std::vector<json>{v};
  if (!v.is_array())
    return world::failure(NtupleTextError{1, "expected an n-tuple or an array of them"});
  std::vector<json> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_object()) {
      return world::failure(NtupleTextError{whole.value().line_of("/" + std::to_string(i)),
                                            "an n-tuple is a JSON object"});
    }
    out.push_back(v[i]);
  }
  return out;
}

}  // namespace construe::solver
