#include "construe/eval/check.hpp"
#include "construe/text/strings.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "construe/world/located_json.hpp"

namespace construe::eval {

using construe::text::trim;
namespace {

using Kind = corpus::Expectation::Kind;
using nlohmann::json;

std::vector<std::string> words(std::string_view s) {
  std::istringstream in{std::string(s)};
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v)
    out += (out.empty() ? "" : " ") + s;
  return out;
}

std::optional<std::string> check_construction(const Table& table, const AnalysisResult& r,
                                              std::string_view text) {
  if (r.analyses.empty()) return "no analysis";
  std::vector<std::string> w = words(text);
  if (w.size() != 1 && w.size() != 3) return "cxn: needs NAME or NAME FROM TO";
  for (const ConstructNode& n : r.analyses.front().tree) {
    if (table.construction_name(n.construction) != w[0]) continue;
    if (w.size() == 1) return std::nullopt;
    if (std::to_string(n.begin) == w[1] && std::to_string(n.end) == w[2]) return std::nullopt;
  }
  return "the best analysis does not use it";
}

std::optional<std::string> check_unknown(const AnalysisResult& r, std::string_view text) {
  std::vector<std::string> got;
  for (std::uint32_t p : r.unknown_words)
    got.push_back(r.tokens[p].text);
  if (words(text) == got) return std::nullopt;
  return "unknown words are [" + join(got) + "]";
}

// "POINTER = JSON" or "POINTER absent".
// "POINTER = JSON" or "POINTER absent" against a JSON value (`key` names the line's kind
// in the messages).
std::optional<std::string> check_pointer(const json& ntuple, std::string_view text,
                                         const std::string& key) {
  std::string t(trim(text));
  std::size_t sp = t.find(' ');
  if (t.empty() || t.front() != '/' || sp == std::string::npos)
    return key + " needs 'POINTER = JSON' or 'POINTER absent'";
  std::string rest(trim(std::string_view(t).substr(sp)));
  json::json_pointer pointer;
  try {
    pointer = json::json_pointer(t.substr(0, sp));
  } catch (const json::exception& e) {
    return std::string("bad JSON pointer: ") + e.what();
  }
  const bool present = ntuple.is_object() && ntuple.contains(pointer);
  if (rest == "absent") {
    if (!present) return std::nullopt;
    return "it is " + ntuple.at(pointer).dump();
  }
  if (rest.size() < 2 || rest.front() != '=')
    return key + " needs 'POINTER = JSON' or 'POINTER absent'";
  // Bounded like every JSON input (nesting, size, duplicate keys): world/located_json.hpp.
  auto parsed = world::parse_located_json(rest.substr(1));
  if (!parsed) {
    return key + " the value is not JSON (" + parsed.error().message +
           "): " + std::string(trim(rest.substr(1)));
  }
  const json& want = parsed.value().value;
  if (!present) return "it is absent";
  if (json_close(ntuple.at(pointer), want)) return std::nullopt;
  return "it is " + ntuple.at(pointer).dump();
}

std::optional<std::string> check_ntuple(const json& ntuple, std::string_view text) {
  return check_pointer(ntuple, text, "ntuple:");
}

std::optional<std::string> check_ntuple_file(const json& ntuple, std::string_view text,
                                             const std::string& base_dir) {
  std::filesystem::path path = std::filesystem::path(base_dir) / trim(text);
  auto file = world::read_json_file(path);
  if (!file) return "cannot read " + path.string() + ": " + file.error().message;
  auto parsed = world::parse_located_json(file.value());
  if (!parsed) {
    return path.string() + ":" + std::to_string(parsed.error().line) +
           " is not JSON: " + parsed.error().message;
  }
  const json& want = parsed.value().value;
  if (json_close(ntuple, want)) return std::nullopt;
  // The first differing field, so that the message is short.
  json diff = json::diff(want, ntuple);
  return "it differs: " + (diff.empty() ? ntuple.dump() : diff.front().dump());
}

std::optional<std::string> check_reply_regex(const std::string& reply, std::string_view text) {
  try {
    if (std::regex_search(reply, std::regex(std::string(trim(text))))) return std::nullopt;
  } catch (const std::regex_error& e) {
    return std::string("bad regular expression: ") + e.what();
  }
  return "the reply is \"" + reply + "\"";
}

const world::ObjectInfo* find(const std::vector<world::ObjectInfo>& objects,
                              std::string_view name) {
  for (const world::ObjectInfo& o : objects) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::string position(const world::ObjectInfo& o) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << o.name << " is at " << o.pose.x << ' ' << o.pose.y;
  return s.str();
}

std::optional<std::string> check_world(const Observation& o, std::string_view text) {
  if (!o.solved) return "the world did not run for this turn";
  auto w = parse_world(text);
  if (!w) {
    return "world: needs 'OBJ at X Y within D', 'OBJ near OBJ2 within D', 'OBJ facing DEG "
           "within D' or 'OBJ unmoved'";
  }
  const world::ObjectInfo* now = find(o.after, w->object);
  if (!now) return "there is no object " + w->object;
  if (w->kind == WorldExpectation::Kind::unmoved) {
    const world::ObjectInfo* then = find(o.before, w->object);
    if (then && std::hypot(now->pose.x - then->pose.x, now->pose.y - then->pose.y) < 0.001)
      return std::nullopt;
    return "it moved: " + position(*now);
  }
  if (w->kind == WorldExpectation::Kind::facing) {
    // The angle between the yaws, whichever way round is shorter.
    const double yaw = now->pose.yaw * 180.0 / std::numbers::pi;
    const double off = std::fabs(std::remainder(yaw - w->x, 360.0));
    if (off <= w->within) return std::nullopt;
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(1);
    s << now->name << " faces " << std::remainder(yaw, 360.0) << " degrees, " << off << " off";
    return s.str();
  }
  double x = w->x, y = w->y;
  if (w->kind == WorldExpectation::Kind::near) {
    const world::ObjectInfo* other = find(o.after, w->other);
    if (!other) return "there is no object " + w->other;
    x = other->pose.x;
    y = other->pose.y;
  }
  double d = std::hypot(now->pose.x - x, now->pose.y - y);
  if (d <= w->within) return std::nullopt;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << position(*now) << ", " << d << " m away";
  return s.str();
}

}  // namespace

std::string_view stage_name(Stage s) {
  constexpr std::string_view names[] = {"analysis", "semspec", "ntuple", "solver", "world"};
  return names[static_cast<int>(s)];
}

Stage stage_of(Kind k) {
  switch (k) {
    case Kind::Analysis:
    case Kind::Construction:
    case Kind::Unknown:
      return Stage::analysis;
    case Kind::Fact:
      return Stage::semspec;
    case Kind::NTuple:
    case Kind::NTupleFile:
      return Stage::ntuple;
    case Kind::Status:
    case Kind::Reply:
    case Kind::ReplyRegex:
      return Stage::solver;
    case Kind::World:
    case Kind::State:
      return Stage::world;
  }
  return Stage::analysis;
}

std::string_view key_of(Kind k) {
  switch (k) {
    case Kind::Analysis:
      return "analysis:";
    case Kind::Fact:
      return "fact:";
    case Kind::Construction:
      return "cxn:";
    case Kind::Unknown:
      return "unknown:";
    case Kind::NTuple:
      return "ntuple:";
    case Kind::NTupleFile:
      return "ntuple-file:";
    case Kind::Status:
      return "status:";
    case Kind::Reply:
      return "reply:";
    case Kind::ReplyRegex:
      return "reply~";
    case Kind::World:
      return "world:";
    case Kind::State:
      return "state:";
  }
  return "";
}

std::string analysis_kind(const AnalysisResult& r) {
  if (r.ok && !r.analyses.empty()) return "complete";
  if (r.partial && !r.analyses.empty()) return "partial";
  return "none";
}

bool json_close(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    double x = a.get<double>(), y = b.get<double>();
    return std::fabs(x - y) <= 1e-6 * std::max({1.0, std::fabs(x), std::fabs(y)});
  }
  if (a.type() != b.type()) return false;
  if (a.is_object()) {
    if (a.size() != b.size()) return false;
    for (auto it = a.begin(); it != a.end(); ++it) {
      auto jt = b.find(it.key());
      if (jt == b.end() || !json_close(*it, *jt)) return false;
    }
    return true;
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!json_close(a[i], b[i])) return false;
    }
    return true;
  }
  return a == b;
}

std::optional<WorldExpectation> parse_world(std::string_view text) {
  std::vector<std::string> w = words(text);
  WorldExpectation e;
  auto number = [](const std::string& s, double& out) {
    try {
      std::size_t used = 0;
      out = std::stod(s, &used);
      return used == s.size();
    } catch (...) {
      return false;
    }
  };
  if (w.size() == 2 && w[1] == "unmoved") {
    e.object = w[0];
    return e;
  }
  if (w.size() == 6 && w[1] == "at" && w[4] == "within" && number(w[2], e.x) && number(w[3], e.y) &&
      number(w[5], e.within)) {
    e.kind = WorldExpectation::Kind::at;
    e.object = w[0];
    return e;
  }
  if (w.size() == 5 && w[1] == "facing" && w[3] == "within" && number(w[2], e.x) &&
      number(w[4], e.within)) {
    e.kind = WorldExpectation::Kind::facing;
    e.object = w[0];
    return e;
  }
  if (w.size() == 5 && w[1] == "near" && w[3] == "within" && number(w[4], e.within)) {
    e.kind = WorldExpectation::Kind::near;
    e.object = w[0];
    e.other = w[2];
    return e;
  }
  return std::nullopt;
}

std::optional<std::string> check(const Table& table, const Observation& o,
                                 const corpus::Expectation& e, const std::string& base_dir) {
  const AnalysisResult& r = o.analysis;
  switch (e.kind) {
    case Kind::Analysis: {
      std::string got = analysis_kind(r);
      if (got == trim(e.text)) return std::nullopt;
      return "the analysis is " + got + (r.error.empty() ? "" : " (" + r.error + ")");
    }
    case Kind::Fact: {
      if (r.analyses.empty()) return "there is no analysis";
      return corpus::check_fact(r.analyses.front().semspec, e.text);
    }
    case Kind::Construction:
      return check_construction(table, r, e.text);
    case Kind::Unknown:
      return check_unknown(r, e.text);
    case Kind::NTuple:
      return check_ntuple(o.ntuple, e.text);
    case Kind::NTupleFile:
      return check_ntuple_file(o.ntuple, e.text, base_dir);
    case Kind::Status:
      if (!o.solved) return "the solver did not run for this turn";
      if (o.status == trim(e.text)) return std::nullopt;
      return "the status is " + o.status + " (reply \"" + o.reply + "\")";
    case Kind::Reply:
      if (!o.solved) return "the solver did not run for this turn";
      if (o.reply == trim(e.text)) return std::nullopt;
      return "the reply is \"" + o.reply + "\"";
    case Kind::ReplyRegex:
      if (!o.solved) return "the solver did not run for this turn";
      return check_reply_regex(o.reply, e.text);
    case Kind::World:
      return check_world(o, e.text);
    case Kind::State:
      if (!o.solved) return "the solver did not run for this turn";
      return check_pointer(o.state, e.text, "state:");
  }
  return "unknown expectation";
}

}  // namespace construe::eval
