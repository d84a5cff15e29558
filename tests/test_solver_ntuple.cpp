// Reading n-tuples: the contract's shapes, units, and errors that name the field.
#include <catch2/catch.hpp>

#include "ntuple.hpp"

using namespace construe::solver;
using nlohmann::json;

TEST_CASE("a command n-tuple reads into typed parts", "[solver][ntuple]") {
  const json j = json::parse(R"({"predicate_type": "command", "return_type": "error_descriptor",
    "addressee": {"type": "robot", "referent": "robot1", "givenness": "definite"},
    "process": {"kind": "caused_motion", "action": "push",
                "acted_upon": {"type": "box", "givenness": "definite", "color": "red", "size": "small",
                               "location": {"relation": "near", "object": {"type": "box", "color": "green"}}},
                "heading": "south", "distance": {"value": 50, "units": "centimeter"}, "speed": 0.8}})");
  auto r = parse_request(j);
  REQUIRE(r.has_value());
  const Request& req = r.value();
  CHECK(req.type == PredicateType::command);
  REQUIRE(req.addressees.size() == 1);
  CHECK(req.addressees[0].referent == "robot1");
  REQUIRE(req.process);
  const Process& p = *req.process;
  CHECK(p.kind == ProcessKind::caused_motion);
  CHECK(p.heading == Heading::south);
  CHECK(*p.distance == Approx(0.5));
  CHECK(p.speed == 0.8);
  REQUIRE(p.acted_upon.size() == 1);
  CHECK(p.acted_upon[0].pointer == "/process/acted_upon");
  CHECK(p.acted_upon[0].size == SizeWord::small);
  REQUIRE(p.acted_upon[0].location);
  CHECK(p.acted_upon[0].location->relation == Relation::near);
  CHECK(p.acted_upon[0].location->landmarks.at(0).pointer == "/process/acted_upon/location/object");
}

TEST_CASE("distances convert to metres", "[solver][ntuple]") {
  const std::pair<const char*, double> cases[] = {
      {"meter", 2.0}, {"centimeter", 0.02}, {"square", 2.0}, {"inch", 0.0508}, {"foot", 0.6096}};
  for (const auto& [units, metres] : cases) {
    json j = {{"predicate_type", "command"},
              {"return_type", "error_descriptor"},
              {"process",
               {{"kind", "motion"},
                {"heading", "north"},
                {"distance", {{"value", 2}, {"units", units}}}}}};
    auto r = parse_request(j);
    REQUIRE(r.has_value());
    CHECK(*r.value().process->distance == Approx(metres));
  }
}

TEST_CASE("several addressees are a list", "[solver][ntuple]") {
  const json j = json::parse(R"({"predicate_type": "command", "return_type": "error_descriptor",
    "addressee": [{"type": "robot", "referent": "robot1"}, {"type": "robot", "referent": "robot2"}],
    "process": {"kind": "stop"}})");
  auto r = parse_request(j);
  REQUIRE(r.has_value());
  REQUIRE(r.value().addressees.size() == 2);
  CHECK(r.value().addressees[1].pointer == "/addressee/1");
}

TEST_CASE("unusable n-tuples are rejected at the field", "[solver][ntuple]") {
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
  };
  for (const auto& [text, pointer] : cases) {
    INFO(text);
    auto r = parse_request(json::parse(text));
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().pointer == pointer);
    CHECK_FALSE(r.error().message.empty());
  }
}

TEST_CASE("an n-tuple nested without end is refused, not a crash", "[solver][ntuple]") {
  json j = {
      {"predicate_type", "fragment"}, {"return_type", "none"}, {"fragment", {{"type", "box"}}}};
  json* at = &j["fragment"];
  for (int i = 0; i < 2000; ++i) {
    (*at)["location"] = {{"relation", "near"}, {"object", {{"type", "box"}}}};
    at = &(*at)["location"]["object"];
  }
  auto r = parse_request(j);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().message == "nested too deeply");
}
