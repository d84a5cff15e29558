// The typed request: reading n-tuples (the contract's shapes, units, errors that name the
// field), writing them back, and the names of its enums.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>

#include "construe/request/request.hpp"
#include "support/json_schema.hpp"

using namespace construe::request;
using nlohmann::json;

namespace {

// The units of a task (the robot templates give these).
const Units kUnits{
    {"meter", 1.0}, {"centimeter", 0.01}, {"square", 1.0}, {"inch", 0.0254}, {"foot", 0.3048}};

}  // namespace

TEST_CASE("a command n-tuple reads into typed parts", "[request]") {
  const json j = json::parse(R"({"predicate_type": "command", "return_type": "error_descriptor",
    "addressee": {"type": "robot", "referent": "robot1", "givenness": "definite"},
    "process": {"kind": "caused_motion", "action": "push",
                "acted_upon": {"type": "box", "givenness": "definite", "color": "red", "size": "small",
                               "location": {"relation": "near", "object": {"type": "box", "color": "green"}}},
                "heading": "south", "distance": {"value": 50, "units": "centimeter"}, "speed": 0.8}})");
  auto r = from_json(j, kUnits);
  REQUIRE(r.has_value());
  const Request& req = r.value();
  CHECK(req.type == PredicateType::command);
  REQUIRE(req.addressees.size() == 1);
  CHECK(req.addressees[0].referent == "robot1");
  REQUIRE(req.process);
  const Process& p = *req.process;
  CHECK(p.kind == ProcessKind::caused_motion);
  CHECK(p.heading == Heading::south);
  REQUIRE(p.distance);
  CHECK(p.distance->metres == Approx(0.5));
  CHECK(p.distance->units == "centimeter");
  CHECK(p.speed == 0.8);
  REQUIRE(p.acted_upon.size() == 1);
  CHECK(p.acted_upon[0].pointer == "/process/acted_upon");
  CHECK(p.acted_upon[0].size == SizeWord::small);
  REQUIRE(p.acted_upon[0].location);
  CHECK(p.acted_upon[0].location->relation == Relation::near);
  CHECK(p.acted_upon[0].location->landmarks.at(0).pointer == "/process/acted_upon/location/object");
}

TEST_CASE("distances convert to metres with the task's units", "[request]") {
  const std::pair<const char*, double> cases[] = {
      {"meter", 2.0}, {"centimeter", 0.02}, {"square", 2.0}, {"inch", 0.0508}, {"foot", 0.6096}};
  for (const auto& [units, metres] : cases) {
    json j = {{"predicate_type", "command"},
              {"return_type", "error_descriptor"},
              {"process",
               {{"kind", "motion"},
                {"heading", "north"},
                {"distance", {{"value", 2}, {"units", units}}}}}};
    auto r = from_json(j, kUnits);
    REQUIRE(r.has_value());
    CHECK(r.value().process->distance->metres == Approx(metres));
  }
  // A unit the task does not name is refused where it is said.
  const json furlong = {
      {"predicate_type", "command"},
      {"return_type", "error_descriptor"},
      {"process", {{"kind", "motion"}, {"distance", {{"value", 2}, {"units", "meter"}}}}}};
  auto none = from_json(furlong, Units{{"furlong", 201.168}});
  REQUIRE_FALSE(none.has_value());
  CHECK(none.error().pointer == "/process/distance/units");
}

TEST_CASE("several addressees are a list", "[request]") {
  const json j = json::parse(R"({"predicate_type": "command", "return_type": "error_descriptor",
    "addressee": [{"type": "robot", "referent": "robot1"}, {"type": "robot", "referent": "robot2"}],
    "process": {"kind": "stop"}})");
  auto r = from_json(j);
  REQUIRE(r.has_value());
  REQUIRE(r.value().addressees.size() == 2);
  CHECK(r.value().addressees[1].pointer == "/addressee/1");
}

TEST_CASE("unusable n-tuples are rejected at the field", "[request]") {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"return_type": "none"})", "/predicate_type"},
      {R"({"predicate_type": "order", "return_type": "none"})", "/predicate_type"},
      {R"({"predicate_type": "command", "return_type": "none"})", "/process"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "heading": "up"}})",
       "/process/heading"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "distance": {"value": 1, "units": "mile"}}})",
       "/process/distance/units"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "speed": 3}})",
       "/process/speed"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "serial"}})",
       "/process/processes"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "caused_motion", "acted_upon": {"color": "red"}}})",
       "/process/acted_upon/type"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "goal": {"relation": "between", "object": {"type": "box"}}}})",
       "/process/goal"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "goal": {"relation": "location", "x": 1}}})",
       "/process/goal"},
      {R"({"predicate_type": "query", "return_type": "none", "query": {"predication": {"protagonist": {"type": "box", "colour": "red"}}}})",
       "/query/predication/protagonist/colour"},
      {R"({"predicate_type": "query", "return_type": "none", "query": {"specific_wh": "why", "predication": {"protagonist": {"type": "box"}}}})",
       "/query/specific_wh"},
      {R"({"predicate_type": "conditional", "return_type": "none", "process": {"kind": "stop"}})",
       "/condition"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "stop"}, "extra": 1})",
       "/extra"},
      {R"({"predicate_type": "command", "return_type": "list", "process": {"kind": "stop"}})",
       "/return_type"},
      {R"({"version": 4, "predicate_type": "command", "return_type": "none", "process": {"kind": "stop"}})",
       "/version"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "caused_motion", "acted_upon": {"type": "card", "features": {"Rank": "five"}}}})",
       "/process/acted_upon/features/Rank"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "caused_motion", "acted_upon": {"type": "card", "features": {"rank": 5}}}})",
       "/process/acted_upon/features/rank"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "caused_motion", "acted_upon": {"type": "card", "features": ["rank"]}}})",
       "/process/acted_upon/features"},
      {R"({"predicate_type": "query", "return_type": "boolean", "query": {"predication": {"protagonist": {"type": "card"}, "property": {"name": "the suit", "value": "hearts"}}}})",
       "/query/predication/property/name"},
      {R"({"predicate_type": "query", "return_type": "property", "query": {"specific_wh": "what", "asked_property": "", "predication": {"protagonist": {"type": "card"}}}})",
       "/query/asked_property"},
      {R"({"version": 0, "predicate_type": "command", "return_type": "none", "process": {"kind": "stop"}})",
       "/version"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "refrain"}})",
       "/process/process"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "turn"}})",
       "/process"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "goal": {"relation": "previous_place", "object": {"type": "box"}}}})",
       "/process/goal"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "turn", "heading": "north", "rotation": "left"}})",
       "/process"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "turn", "rotation": "up"}})",
       "/process/rotation"},
      {R"({"predicate_type": "query", "return_type": "boolean", "query": {"predication": {"protagonist": {"type": "box"}, "negated": "yes"}}})",
       "/query/predication/negated"},
      {R"({"predicate_type": "command", "return_type": "none", "process": {"kind": "motion", "control_state": "paused"}})",
       "/process/control_state"},
  };
  for (const auto& [text, pointer] : cases) {
    INFO(text);
    auto r = from_json(json::parse(text));
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().pointer == pointer);
    CHECK_FALSE(r.error().message.empty());
  }
}

TEST_CASE("an n-tuple nested without end is refused, not a crash", "[request]") {
  json j = {
      {"predicate_type", "fragment"}, {"return_type", "none"}, {"fragment", {{"type", "box"}}}};
  json* at = &j["fragment"];
  for (int i = 0; i < 2000; ++i) {
    (*at)["location"] = {{"relation", "near"}, {"object", {{"type", "box"}}}};
    at = &(*at)["location"]["object"];
  }
  auto r = from_json(j);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().message == "nested too deeply");
}

namespace {

// The names of an enum in the JSON form.
template <class E>
std::set<std::string> cxx_names() {
  std::set<std::string> out;
  for (const auto& n : names<E>())
    out.emplace(n.name);
  return out;
}

std::set<std::string> schema_names(const char* pointer) {
  std::set<std::string> out;
  for (const json& v : construe::testing::ntuple_schema().at(json::json_pointer(pointer)))
    out.insert(v.get<std::string>());
  return out;
}

}  // namespace

TEST_CASE("the schema's enumerations are the request's enums, name for name", "[request]") {
  CHECK(schema_names("/properties/predicate_type/enum") == cxx_names<PredicateType>());
  CHECK(schema_names("/properties/return_type/enum") == cxx_names<ReturnType>());
  CHECK(schema_names("/definitions/heading/enum") == cxx_names<Heading>());
  CHECK(schema_names("/definitions/object/properties/givenness/enum") == cxx_names<Givenness>());
  CHECK(schema_names("/definitions/object/properties/number/enum") == cxx_names<Number>());
  CHECK(schema_names("/definitions/object/properties/size/enum") == cxx_names<SizeWord>());
  CHECK(schema_names("/definitions/object/properties/degree/enum") == cxx_names<Degree>());
  CHECK(schema_names("/definitions/location/properties/relation/enum") == cxx_names<Relation>());
  CHECK(schema_names("/definitions/process/properties/kind/enum") == cxx_names<ProcessKind>());
  CHECK(schema_names("/definitions/process/properties/rotation/enum") == cxx_names<Rotation>());
  CHECK(schema_names("/definitions/process/properties/control_state/enum") ==
        cxx_names<ControlState>());
  CHECK(schema_names("/definitions/predication/properties/property/properties/degree/enum") ==
        cxx_names<Degree>());
  CHECK(schema_names("/definitions/query/properties/specific_wh/enum") == cxx_names<Wh>());
  CHECK(schema_names("/properties/reason/enum") == cxx_names<Unmatched>());
  CHECK(schema_names("/definitions/predication/properties/activity/enum") == cxx_names<Activity>());
  const json& version =
      construe::testing::ntuple_schema().at("/properties/version/enum"_json_pointer);
  json versions = json::array();
  for (std::uint32_t v = kOldestVersion; v <= kVersion; ++v)
    versions.push_back(v);
  CHECK(version == versions);
}

TEST_CASE("every enum name reads back as its value", "[request]") {
  for (const auto& n : names<Relation>())
    CHECK(parse_name<Relation>(n.name) == n.value);
  for (const auto& n : names<Heading>())
    CHECK(name(n.value) == n.name);
  CHECK_FALSE(parse_name<Heading>("up"));
}

TEST_CASE("a request written and read again is the same request", "[request]") {
  const json j = json::parse(R"({"predicate_type": "conditional", "return_type": "error_descriptor",
    "utterance": "if box1 is red push it and box2 north",
    "addressee": [{"type": "robot", "referent": "robot1"}, {"type": "robot", "referent": "robot2"}],
    "condition": {"protagonist": {"type": "box", "referent": "box1", "givenness": "definite"},
                  "property": {"name": "color", "value": "red"}},
    "process": {"kind": "serial", "processes": [
      {"kind": "caused_motion", "action": "push", "speed": 0.9,
       "acted_upon": [{"type": "box", "pronoun": "personal", "number": "singular"},
                      {"type": "box", "referent": "box2", "degree": "positive"}],
       "heading": "north", "distance": {"value": 3, "units": "inch"}},
      {"kind": "motion", "goal": {"relation": "between",
        "object": {"type": "box", "color": "red", "size": "small", "degree": "superlative"},
        "second_object": {"type": "box", "givenness": "wh", "number": "plural"}}},
      {"kind": "motion", "goal": {"relation": "location", "x": 1.5, "y": -2}, "control_state": "ended"}]}})");
  auto r = from_json(j, kUnits);
  REQUIRE(r.has_value());
  json expected = j;
  expected["version"] = kVersion;
  CHECK(to_json(r.value()) == expected);
  auto again = from_json(to_json(r.value()), kUnits);
  REQUIRE(again.has_value());
  CHECK(to_json(again.value()) == expected);
  const Process& push = again.value().process->steps.at(0);
  CHECK(push.acted_upon.at(1).pointer == "/process/processes/0/acted_upon/1");
  CHECK(push.acted_upon.at(0).pronoun == "personal");
  CHECK(push.distance->metres == Approx(3 * 0.0254));
}

TEST_CASE("a task's features, property names and places read and write back", "[request]") {
  const json j = json::parse(R"({"predicate_type": "conditional", "return_type": "error_descriptor",
    "condition": {"protagonist": {"type": "card", "features": {"rank": "ace"}},
                  "property": {"name": "state", "value": "free"}},
    "process": {"kind": "caused_motion", "action": "put",
                "acted_upon": {"type": "card", "color": "red",
                               "features": {"rank": "five", "suit": "hearts"}},
                "goal": {"relation": "on", "object": {"type": "foundation"}}}})");
  auto r = from_json(j);
  REQUIRE(r.has_value());
  const ObjectDescriptor& card = r.value().process->acted_upon.at(0);
  CHECK(card.features == std::map<std::string, std::string>{{"rank", "five"}, {"suit", "hearts"}});
  CHECK(r.value().process->goal->relation == Relation::on);
  CHECK(r.value().condition->property->name == "state");
  json expected = j;
  expected["version"] = kVersion;
  CHECK(to_json(r.value()) == expected);
  CHECK(construe::testing::validate(construe::testing::ntuple_schema(), expected).empty());
  json bad = expected;
  bad["process"]["acted_upon"]["features"]["Suit"] = "hearts";
  CHECK_FALSE(construe::testing::validate(construe::testing::ntuple_schema(), bad).empty());
}

TEST_CASE("a query and a fragment keep their parts when written", "[request]") {
  const json q = json::parse(R"({"predicate_type": "query", "return_type": "property",
    "query": {"specific_wh": "what", "asked_property": "size",
              "predication": {"protagonist": {"type": "box", "color": "red"},
                              "comparison": {"property": "size", "direction": "less",
                                             "object": {"type": "box", "referent": "box1"}}}}})");
  auto r = from_json(q);
  REQUIRE(r.has_value());
  CHECK(r.value().return_type == ReturnType::property);
  json expected = q;
  expected["version"] = kVersion;
  CHECK(to_json(r.value()) == expected);
  const json f = json::parse(R"({"predicate_type": "fragment", "return_type": "none",
    "fragment": {"type": "box", "givenness": "definite", "size": "small", "anaphoric_one": true}})");
  auto fr = from_json(f);
  REQUIRE(fr.has_value());
  CHECK(to_json(fr.value()).at("fragment") == f.at("fragment"));
}

TEST_CASE("the specializer's n-tuple reads with its internal fields, which are never written",
          "[request]") {
  const json j = json::parse(R"({"predicate_type": "command", "return_type": "error_descriptor",
    "_note": "passed over",
    "process": {"kind": "caused_motion", "action": "push",
                "acted_upon": {"pronoun": "personal", "number": "singular", "_gender": "feminine",
                               "_accepts": "@movable", "_other": 1}}})");
  auto r = read_specialized(j, kUnits);
  REQUIRE(r.has_value());
  const ObjectDescriptor& it = r.value().process->acted_upon.at(0);
  CHECK(it.type.empty());  // no category yet: the discourse gives one
  CHECK(it.gender == "feminine");
  CHECK(it.accepts == "@movable");
  const json written = to_json(r.value());
  CHECK(written["process"]["acted_upon"] == json{{"pronoun", "personal"}, {"number", "singular"}});
  // The contract's form has no internal fields and no descriptor without a category.
  auto strict = from_json(j, kUnits);
  REQUIRE_FALSE(strict.has_value());
  CHECK(strict.error().pointer == "/_note");
  json typed = j;
  typed.erase("_note");
  typed["process"]["acted_upon"] = {{"pronoun", "personal"}};
  auto untyped = from_json(typed, kUnits);
  REQUIRE_FALSE(untyped.has_value());
  CHECK(untyped.error().pointer == "/process/acted_upon/type");
  // Internal fields are still checked where they are read.
  json bad = j;
  bad["process"]["acted_upon"]["_gender"] = 3;
  auto b = read_specialized(bad, kUnits);
  REQUIRE_FALSE(b.has_value());
  CHECK(b.error().pointer == "/process/acted_upon/_gender");
}
