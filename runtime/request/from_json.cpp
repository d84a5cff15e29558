// The n-tuple's JSON read into the typed request: the contract of docs/ntuple.schema.json
// checked field by field, each fault reported at its JSON pointer.
#include <algorithm>
#include <cmath>
#include <utility>

#include "construe/request/request.hpp"

namespace construe::request {

namespace {

using construe::failure;
using nlohmann::json;

Error error_at(const std::string& pointer, std::string message) {
  return {pointer, std::move(message)};
}

// Descriptors and processes nest (locations name objects, serials hold processes); an
// untrusted n-tuple nested without end would exhaust the stack.
constexpr long kMaxDepth = 64;

bool too_deep(const std::string& pointer) {
  return std::count(pointer.begin(), pointer.end(), '/') > kMaxDepth;
}

// How an n-tuple is read: in the contract's form, or in the specializer's, where a descriptor
// may name no category yet and the fields whose names start with '_' are internal.
struct Form {
  const Units& units;
  bool specialized = false;
};

bool internal(const Form& f, std::string_view key) {
  return f.specialized && !key.empty() && key.front() == '_';
}

std::optional<Error> only_known(const json& j, const std::string& at, const Form& f,
                                std::initializer_list<std::string_view> known) {
  if (!j.is_object()) return error_at(at, "must be an object");
  for (const auto& [key, value] : j.items()) {
    if (internal(f, key)) continue;
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string message = "unknown field '";
      message.append(key).append("'");
      return error_at(at + "/" + key, message);
    }
  }
  return std::nullopt;
}

Parsed<std::string> string_field(const json& j, const std::string& at, const char* key) {
  const json& v = j.at(key);
  if (!v.is_string()) return failure(error_at(at + "/" + key, "must be a string"));
  return v.get<std::string>();
}

Parsed<bool> bool_field(const json& j, const std::string& at, const char* key) {
  const json& v = j.at(key);
  if (!v.is_boolean()) return failure(error_at(at + "/" + key, "must be a boolean"));
  return v.get<bool>();
}

template <class E>
Parsed<E> enum_field(const json& j, const std::string& at, const char* key) {
  auto s = string_field(j, at, key);
  if (!s) return failure(s.error());
  if (auto value = parse_name<E>(s.value())) return *value;
  return failure(error_at(at + "/" + key, "'" + s.value() + "' is not a known " + key));
}

Parsed<double> number_field(const json& j, const std::string& at, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    return failure(error_at(at + "/" + key, "must be a finite number"));
  return v.get<double>();
}

// A name the task's templates give a property or a feature: lower-case letters, digits and
// '_', starting with a letter ("suit", "face_up").
bool is_task_name(std::string_view name) {
  if (name.empty() || name.size() > 64 || name.front() < 'a' || name.front() > 'z') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

Parsed<std::string> task_name_field(const json& j, const std::string& at, const char* key) {
  auto s = string_field(j, at, key);
  if (!s) return s;
  if (!is_task_name(s.value()))
    return failure(error_at(at + "/" + key, "'" + s.value() + "' is not a property name"));
  return s;
}

// A descriptor's features: an object of string values keyed by the task's names.
Parsed<std::map<std::string, std::string>> parse_features(const json& j, const std::string& at) {
  if (!j.is_object()) return failure(error_at(at, "must be an object"));
  std::map<std::string, std::string> features;
  for (const auto& [key, value] : j.items()) {
    if (!is_task_name(key))
      return failure(error_at(at + "/" + key, "'" + key + "' is not a feature name"));
    if (!value.is_string()) return failure(error_at(at + "/" + key, "must be a string"));
    features.emplace(key, value.get<std::string>());
  }
  return features;
}

Parsed<ObjectDescriptor> read_object(const json& j, const std::string& at, const Form& f);

Parsed<LocationDescriptor> parse_location(const json& j, const std::string& at, const Form& f) {
  if (auto e = only_known(j, at, f, {"relation", "object", "second_object", "x", "y"}))
    return failure(*e);
  if (!j.contains("relation")) return failure(error_at(at + "/relation", "missing relation"));
  LocationDescriptor loc;
  loc.pointer = at;
  auto rel = enum_field<Relation>(j, at, "relation");
  if (!rel) return failure(rel.error());
  loc.relation = rel.value();
  if (loc.relation == Relation::location) {
    if (!j.contains("x") || !j.contains("y"))
      return failure(error_at(at, "a location needs x and y"));
    auto x = number_field(j, at, "x");
    if (!x) return failure(x.error());
    auto y = number_field(j, at, "y");
    if (!y) return failure(y.error());
    loc.point = Point{x.value(), y.value()};
    return loc;
  }
  for (const char* key : {"object", "second_object"}) {
    if (!j.contains(key)) continue;
    auto o = read_object(j.at(key), at + "/" + key, f);
    if (!o) return failure(o.error());
    loc.landmarks.push_back(o.value());
  }
  // A place the world remembers for the robot ("go back") has no landmark.
  const bool remembered =
      loc.relation == Relation::start_point || loc.relation == Relation::previous_place;
  const std::size_t wanted = remembered ? 0 : loc.relation == Relation::between ? 2 : 1;
  if (loc.landmarks.size() != wanted) {
    return failure(error_at(at, std::string("relation '") + std::string(name(loc.relation)) +
                                    (wanted == 0   ? "' takes no object"
                                     : wanted == 2 ? "' needs object and second_object"
                                                   : "' needs an object")));
  }
  return loc;
}

Parsed<Distance> parse_distance(const json& j, const std::string& at, const Form& f) {
  if (auto e = only_known(j, at, f, {"value", "units"})) return failure(*e);
  if (!j.contains("value") || !j.contains("units"))
    return failure(error_at(at, "a distance needs value and units"));
  auto v = number_field(j, at, "value");
  if (!v) return failure(v.error());
  auto u = string_field(j, at, "units");
  if (!u) return failure(u.error());
  for (const Unit& unit : f.units) {
    if (unit.name == u.value()) return Distance{v.value(), u.value(), v.value() * unit.metres};
  }
  return failure(error_at(at + "/units", "'" + u.value() + "' is not a known unit"));
}

Parsed<Predication> parse_predication(const json& j, const std::string& at, const Form& f);

Parsed<Process> parse_process(const json& j, const std::string& at, const Form& f) {
  if (too_deep(at)) return failure(error_at(at, "nested too deeply"));
  if (auto e = only_known(
          j, at, f,
          {"kind", "action", "protagonist", "acted_upon", "heading", "distance", "speed", "goal",
           "rotation", "facing", "control_state", "processes", "condition", "process"})) {
    return failure(*e);
  }
  if (!j.contains("kind")) return failure(error_at(at + "/kind", "missing kind"));
  Process p;
  p.pointer = at;
  auto kind = enum_field<ProcessKind>(j, at, "kind");
  if (!kind) return failure(kind.error());
  p.kind = kind.value();
  if (j.contains("action")) {
    auto a = string_field(j, at, "action");
    if (!a) return failure(a.error());
    p.action = a.value();
  }
  if (j.contains("protagonist")) {
    auto o = read_object(j.at("protagonist"), at + "/protagonist", f);
    if (!o) return failure(o.error());
    p.protagonist = o.value();
  }
  if (j.contains("acted_upon")) {
    const json& moved = j.at("acted_upon");
    const bool group = moved.is_array();
    p.acted_upon_group = group;
    if (group && moved.empty())
      return failure(error_at(at + "/acted_upon", "a group of objects needs members"));
    for (std::size_t i = 0; i < (group ? moved.size() : 1); ++i) {
      const std::string where = at + "/acted_upon" + (group ? "/" + std::to_string(i) : "");
      auto o = read_object(group ? moved.at(i) : moved, where, f);
      if (!o) return failure(o.error());
      p.acted_upon.push_back(o.value());
    }
  }
  if (j.contains("heading")) {
    auto h = enum_field<Heading>(j, at, "heading");
    if (!h) return failure(h.error());
    p.heading = h.value();
  }
  if (j.contains("distance")) {
    auto d = parse_distance(j.at("distance"), at + "/distance", f);
    if (!d) return failure(d.error());
    if (d.value().value < 0.0)
      return failure(error_at(at + "/distance", "a distance is not negative"));
    p.distance = d.value();
  }
  if (j.contains("speed")) {
    auto s = number_field(j, at, "speed");
    if (!s) return failure(s.error());
    if (s.value() < 0.0 || s.value() > 1.0)
      return failure(error_at(at + "/speed", "speed is between 0 and 1"));
    p.speed = s.value();
  }
  if (j.contains("goal")) {
    auto g = parse_location(j.at("goal"), at + "/goal", f);
    if (!g) return failure(g.error());
    p.goal = g.value();
  }
  if (j.contains("rotation")) {
    auto r = enum_field<Rotation>(j, at, "rotation");
    if (!r) return failure(r.error());
    p.rotation = r.value();
  }
  if (j.contains("facing")) {
    auto o = read_object(j.at("facing"), at + "/facing", f);
    if (!o) return failure(o.error());
    p.facing = o.value();
  }
  if (p.kind == ProcessKind::turn &&
      int(p.heading.has_value()) + int(p.rotation.has_value()) + int(p.facing.has_value()) != 1)
    return failure(error_at(at, "a turn needs one of heading, rotation and facing"));
  if (j.contains("control_state")) {
    auto c = string_field(j, at, "control_state");
    if (!c) return failure(c.error());
    p.control_state = parse_name<ControlState>(c.value());
    if (!p.control_state)
      return failure(error_at(at + "/control_state", "must be ongoing or ended"));
  }
  if (j.contains("processes")) {
    const json& steps = j.at("processes");
    if (!steps.is_array() || steps.empty())
      return failure(error_at(at + "/processes", "must be a non-empty array"));
    for (std::size_t i = 0; i < steps.size(); ++i) {
      auto s = parse_process(steps.at(i), at + "/processes/" + std::to_string(i), f);
      if (!s) return failure(s.error());
      p.steps.push_back(s.value());
    }
  }
  if (p.kind == ProcessKind::serial && p.steps.empty())
    return failure(error_at(at + "/processes", "a serial process needs processes"));
  if (p.kind == ProcessKind::conditional) {
    if (!j.contains("condition"))
      return failure(error_at(at + "/condition", "a conditional process needs a condition"));
    if (!j.contains("process"))
      return failure(error_at(at + "/process", "a conditional process needs a process"));
  }
  if (j.contains("condition")) {
    auto c = parse_predication(j.at("condition"), at + "/condition", f);
    if (!c) return failure(c.error());
    p.condition = std::make_shared<const Predication>(c.value());
  }
  if (p.kind == ProcessKind::refrain && !j.contains("process"))
    return failure(error_at(at + "/process", "a process to refrain from is needed"));
  if (j.contains("process")) {
    auto then = parse_process(j.at("process"), at + "/process", f);
    if (!then) return failure(then.error());
    auto inner = std::make_shared<const Process>(then.value());
    (p.kind == ProcessKind::refrain ? p.refrained : p.consequence) = std::move(inner);
  }
  return p;
}

Parsed<Property> parse_property(const json& j, const std::string& at, const Form& f) {
  if (auto e = only_known(j, at, f, {"name", "value", "degree"})) return failure(*e);
  if (!j.contains("name")) return failure(error_at(at + "/name", "missing name"));
  Property p;
  auto name = task_name_field(j, at, "name");
  if (!name) return failure(name.error());
  p.name = name.value();
  if (j.contains("value")) {
    auto v = string_field(j, at, "value");
    if (!v) return failure(v.error());
    p.value = v.value();
  }
  if (j.contains("degree")) {
    auto d = enum_field<Degree>(j, at, "degree");
    if (!d) return failure(d.error());
    p.degree = d.value();
  }
  // A "what size" question names the property without a value.
  if (p.name == "size" && j.contains("value") && p.value != "big" && p.value != "small")
    return failure(error_at(at + "/value", "a size is big or small"));
  return p;
}

Parsed<Comparison> parse_comparison(const json& j, const std::string& at, const Form& f) {
  if (auto e = only_known(j, at, f, {"property", "direction", "object"})) return failure(*e);
  if (!j.contains("object")) return failure(error_at(at + "/object", "missing object"));
  Comparison c;
  if (j.contains("property")) {
    auto p = string_field(j, at, "property");
    if (!p) return failure(p.error());
    if (p.value() != "size") return failure(error_at(at + "/property", "only size compares"));
  }
  if (j.contains("direction")) {
    auto d = string_field(j, at, "direction");
    if (!d) return failure(d.error());
    if (d.value() != "more" && d.value() != "less")
      return failure(error_at(at + "/direction", "must be more or less"));
    c.more = d.value() == "more";
  }
  auto o = read_object(j.at("object"), at + "/object", f);
  if (!o) return failure(o.error());
  c.object = o.value();
  return c;
}

Parsed<Predication> parse_predication(const json& j, const std::string& at, const Form& f) {
  if (auto e = only_known(
          j, at, f,
          {"protagonist", "property", "relation", "comparison", "category", "negated", "activity"}))
    return failure(*e);
  if (!j.contains("protagonist"))
    return failure(error_at(at + "/protagonist", "missing protagonist"));
  Predication p;
  p.pointer = at;
  auto who = read_object(j.at("protagonist"), at + "/protagonist", f);
  if (!who) return failure(who.error());
  p.protagonist = who.value();
  if (j.contains("property")) {
    auto v = parse_property(j.at("property"), at + "/property", f);
    if (!v) return failure(v.error());
    p.property = v.value();
  }
  if (j.contains("relation")) {
    auto v = parse_location(j.at("relation"), at + "/relation", f);
    if (!v) return failure(v.error());
    p.relation = v.value();
  }
  if (j.contains("comparison")) {
    auto v = parse_comparison(j.at("comparison"), at + "/comparison", f);
    if (!v) return failure(v.error());
    p.comparison = v.value();
  }
  if (j.contains("category")) {
    auto v = read_object(j.at("category"), at + "/category", f);
    if (!v) return failure(v.error());
    p.category = v.value();
  }
  if (j.contains("negated")) {
    auto n = bool_field(j, at, "negated");
    if (!n) return failure(n.error());
    p.negated = n.value();
  }
  if (j.contains("activity")) {
    auto a = enum_field<Activity>(j, at, "activity");
    if (!a) return failure(a.error());
    p.activity = a.value();
  }
  return p;
}

Parsed<Query> parse_query(const json& j, const std::string& at, const Form& f) {
  if (auto e = only_known(j, at, f, {"specific_wh", "asked_property", "predication"}))
    return failure(*e);
  if (!j.contains("predication"))
    return failure(error_at(at + "/predication", "missing predication"));
  Query q;
  if (j.contains("specific_wh")) {
    auto wh = enum_field<Wh>(j, at, "specific_wh");
    if (!wh) return failure(wh.error());
    q.wh = wh.value();
  }
  if (j.contains("asked_property")) {
    auto a = task_name_field(j, at, "asked_property");
    if (!a) return failure(a.error());
    q.asked_property = a.value();
  }
  auto p = parse_predication(j.at("predication"), at + "/predication", f);
  if (!p) return failure(p.error());
  q.predication = p.value();
  return q;
}

Parsed<std::vector<ObjectDescriptor>> parse_addressees(const json& j, const Form& f) {
  std::vector<ObjectDescriptor> out;
  if (j.is_array()) {
    if (j.empty()) return failure(error_at("/addressee", "an addressee list is not empty"));
    for (std::size_t i = 0; i < j.size(); ++i) {
      auto o = read_object(j.at(i), "/addressee/" + std::to_string(i), f);
      if (!o) return failure(o.error());
      out.push_back(o.value());
    }
    return out;
  }
  auto o = read_object(j, "/addressee", f);
  if (!o) return failure(o.error());
  out.push_back(o.value());
  return out;
}

// Parses the optional top-level member `key` with `parse` into `slot`.
template <class T, class F>
std::optional<Error> optional_member(const json& j, const char* key, F parse,
                                     std::optional<T>& slot) {
  if (!j.contains(key)) return std::nullopt;
  auto v = parse(j.at(key), std::string("/") + key);
  if (!v) return v.error();
  slot = v.value();
  return std::nullopt;
}

std::optional<Error> check_required_parts(const Request& r) {
  switch (r.type) {
    case PredicateType::command:
      if (!r.process) return error_at("/process", "a command needs a process");
      break;
    case PredicateType::conditional:
      if (!r.process) return error_at("/process", "a conditional needs a process");
      if (!r.condition) return error_at("/condition", "a conditional needs a condition");
      break;
    case PredicateType::query:
      if (!r.query) return error_at("/query", "a query needs a query");
      break;
    case PredicateType::assertion:
      if (!r.assertion) return error_at("/assertion", "an assertion needs an assertion");
      break;
    case PredicateType::fragment:
      if (!r.fragment) return error_at("/fragment", "a fragment needs a fragment");
      break;
    case PredicateType::not_understood:
      break;
  }
  return std::nullopt;
}

Parsed<ObjectDescriptor> read_object(const json& j, const std::string& at, const Form& f) {
  if (too_deep(at)) return failure(error_at(at, "nested too deeply"));
  if (auto e = only_known(j, at, f,
                          {"type", "givenness", "number", "referent", "color", "size", "features",
                           "degree", "location", "pronoun", "anaphoric_one", "hearer"})) {
    return failure(*e);
  }
  ObjectDescriptor d;
  d.pointer = at;
  if (j.contains("type")) {
    auto type = string_field(j, at, "type");
    if (!type) return failure(type.error());
    d.type = type.value();
  } else if (!f.specialized) {
    return failure(error_at(at + "/type", "missing type"));
  }
  if (j.contains("givenness")) {
    auto g = enum_field<Givenness>(j, at, "givenness");
    if (!g) return failure(g.error());
    d.givenness = g.value();
    d.stated.givenness = true;
  }
  if (j.contains("number")) {
    auto n = enum_field<Number>(j, at, "number");
    if (!n) return failure(n.error());
    d.number = n.value();
    d.stated.number = true;
  }
  for (const auto& [key, slot] :
       {std::pair{"referent", &d.referent}, std::pair{"color", &d.color}}) {
    if (!j.contains(key)) continue;
    auto s = string_field(j, at, key);
    if (!s) return failure(s.error());
    *slot = s.value();
  }
  if (j.contains("size")) {
    auto s = enum_field<SizeWord>(j, at, "size");
    if (!s) return failure(s.error());
    d.size = s.value();
  }
  if (j.contains("features")) {
    auto features = parse_features(j.at("features"), at + "/features");
    if (!features) return failure(features.error());
    d.features = std::move(features).value();
  }
  if (j.contains("degree")) {
    auto g = enum_field<Degree>(j, at, "degree");
    if (!g) return failure(g.error());
    d.degree = g.value();
    d.stated.degree = true;
  }
  if (j.contains("location")) {
    auto l = parse_location(j.at("location"), at + "/location", f);
    if (!l) return failure(l.error());
    d.location = std::make_shared<const LocationDescriptor>(l.value());
  }
  if (j.contains("pronoun")) {
    auto s = string_field(j, at, "pronoun");
    if (!s) return failure(s.error());
    d.pronoun = s.value();
  }
  if (j.contains("anaphoric_one")) {
    auto one = bool_field(j, at, "anaphoric_one");
    if (!one) return failure(one.error());
    d.anaphoric_one = one.value();
  }
  if (j.contains("hearer")) {
    auto hearer = bool_field(j, at, "hearer");
    if (!hearer) return failure(hearer.error());
    d.hearer = hearer.value();
  }
  if (f.specialized) {
    for (const auto& [key, slot] :
         {std::pair{"_gender", &d.gender}, std::pair{"_accepts", &d.accepts}}) {
      if (!j.contains(key)) continue;
      auto s = string_field(j, at, key);
      if (!s) return failure(s.error());
      *slot = s.value();
    }
  }
  return d;
}

Parsed<Request> read_request(const json& j, const Form& f) {
  if (auto e = only_known(
          j, "", f,
          {"version", "predicate_type", "return_type", "utterance", "addressee", "process",
           "condition", "query", "assertion", "fragment", "missing", "reason"})) {
    return failure(*e);
  }
  if (j.contains("version")) {
    const json& v = j.at("version");
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() < kOldestVersion ||
        v.get<std::uint64_t>() > kVersion) {
      return failure(error_at("/version", "this program reads n-tuples of versions " +
                                              std::to_string(kOldestVersion) + " to " +
                                              std::to_string(kVersion)));
    }
  }
  for (const char* key : {"predicate_type", "return_type"}) {
    if (!j.contains(key)) return failure(error_at(std::string("/") + key, "missing field"));
  }
  Request r;
  auto type = enum_field<PredicateType>(j, "", "predicate_type");
  if (!type) return failure(type.error());
  r.type = type.value();
  auto ret = string_field(j, "", "return_type");
  if (!ret) return failure(ret.error());
  const auto return_type = parse_name<ReturnType>(ret.value());
  if (!return_type)
    return failure(error_at("/return_type", "'" + ret.value() + "' is not a return type"));
  r.return_type = *return_type;
  if (j.contains("utterance")) {
    auto u = string_field(j, "", "utterance");
    if (!u) return failure(u.error());
    r.utterance = u.value();
  }
  if (j.contains("addressee")) {
    auto a = parse_addressees(j.at("addressee"), f);
    if (!a) return failure(a.error());
    r.addressees = a.value();
    r.addressee_group = j.at("addressee").is_array();
  }
  // Each part read in the same form.
  const auto in_form = [&f](auto parse) {
    return [&f, parse](const json& part, const std::string& at) { return parse(part, at, f); };
  };
  if (auto e = optional_member(j, "process", in_form(parse_process), r.process)) return failure(*e);
  if (auto e = optional_member(j, "condition", in_form(parse_predication), r.condition))
    return failure(*e);
  if (auto e = optional_member(j, "assertion", in_form(parse_predication), r.assertion))
    return failure(*e);
  if (auto e = optional_member(j, "query", in_form(parse_query), r.query)) return failure(*e);
  if (auto e = optional_member(j, "fragment", in_form(read_object), r.fragment)) return failure(*e);
  if (j.contains("missing")) {
    const json& m = j.at("missing");
    if (!m.is_array()) return failure(error_at("/missing", "must be an array of strings"));
    for (const json& s : m) {
      if (!s.is_string()) return failure(error_at("/missing", "must be an array of strings"));
      r.missing.push_back(s.get<std::string>());
    }
  }
  if (j.contains("reason")) {
    auto reason = enum_field<Unmatched>(j, "", "reason");
    if (!reason) return failure(reason.error());
    r.reason = reason.value();
  }
  if (auto e = check_required_parts(r)) return failure(*e);
  return r;
}

}  // namespace

Parsed<ObjectDescriptor> object_from_json(const json& j, const std::string& pointer) {
  return read_object(j, pointer, Form{{}, false});
}

Parsed<Request> from_json(const json& j, const Units& units) {
  return read_request(j, Form{units, false});
}

Parsed<Request> read_specialized(const json& j, const Units& units) {
  return read_request(j, Form{units, true});
}

}  // namespace construe::request
