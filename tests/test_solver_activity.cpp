// What a robot carried out ("what did you do?"), kept in the solver's session and taken
// back with the world's snapshot; how far things are ("how far is box4 from box2?"); and the
// nearest and farthest of several objects ("the box closest to box2"). N-tuples written by
// hand, on the default world.
#include <catch2/catch.hpp>
#include <filesystem>

#include "construe/solver/solver.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "test_reply_support.hpp"
#include "test_world_support.hpp"

using namespace construe;
using nlohmann::json;

namespace {

using construe::testing::default_world;

json robot(const std::string& name) {
  return {{"type", "robot"}, {"referent", name}};
}

json box(const std::string& name) {
  return {{"type", "box"}, {"referent", name}};
}

json hearer() {
  return {{"type", "robot"}, {"hearer", true}, {"givenness", "definite"}};
}

json push_north(const std::string& name) {
  return {{"predicate_type", "command"},
          {"return_type", "error_descriptor"},
          {"process",
           {{"kind", "caused_motion"},
            {"action", "push"},
            {"acted_upon", box(name)},
            {"heading", "north"}}}};
}

json asked_activity(const char* activity, const json& addressee = nullptr) {
  json j{{"predicate_type", "query"},
         {"return_type", "property"},
         {"query",
          {{"specific_wh", "what"},
           {"predication", {{"protagonist", hearer()}, {"activity", activity}}}}}};
  if (!addressee.is_null()) j["addressee"] = addressee;
  return j;
}

json how_far(const json& protagonist, const json& from) {
  return {{"predicate_type", "query"},
          {"return_type", "distance"},
          {"query",
           {{"specific_wh", "how_far"},
            {"predication",
             {{"protagonist", protagonist},
              {"relation", {{"relation", "away_from"}, {"object", from}}}}}}}};
}

std::string said(const json& ntuple, world::RobotApi& w, solver::Session& session) {
  return testing::worded(solver::solve(ntuple, testing::robot_units(), w, session)).reply;
}

}  // namespace

TEST_CASE("what a robot did is the last command it carried out", "[solver][activity]") {
  world::SimWorld w = default_world();
  solver::Session session;
  CHECK(said(asked_activity("completed"), w, session) == "I haven't done anything yet.");
  CHECK(said(asked_activity("ongoing"), w, session) == "Nothing now; I haven't done anything yet.");
  REQUIRE(said(push_north("box1"), w, session) == "OK, I pushed box1 1.0 m north.");
  CHECK(said(asked_activity("completed"), w, session) == "I pushed box1 1.0 m north.");
  CHECK(said(asked_activity("ongoing"), w, session) ==
        "Nothing now; before this, I pushed box1 1.0 m north.");
  // Another robot has done nothing.
  CHECK(said(asked_activity("completed", robot("robot2")), w, session) ==
        "I haven't done anything yet.");
}

TEST_CASE("a refused command and a question carry nothing out", "[solver][activity]") {
  world::SimWorld w = default_world();
  solver::Session session;
  REQUIRE(said(push_north("box1"), w, session) == "OK, I pushed box1 1.0 m north.");
  // box4 has no room to the north (box2 is there): refused, nothing moved.
  CHECK(said(push_north("box4"), w, session).rfind("I can't push box4", 0) == 0);
  CHECK(said(how_far(box("box4"), box("box2")), w, session) == "box4 is 1.1 m from box2.");
  CHECK(said(asked_activity("completed"), w, session) == "I pushed box1 1.0 m north.");
  CHECK(session.carried.size() == 1);
}

TEST_CASE("a restored snapshot takes back what was carried out after it", "[solver][activity]") {
  world::SimWorld w = default_world();
  solver::Session session;
  REQUIRE(said(push_north("box1"), w, session) == "OK, I pushed box1 1.0 m north.");
  const world::Snapshot between = w.snapshot();
  REQUIRE(said(push_north("box3"), w, session) == "OK, I pushed box3 1.0 m north.");
  CHECK(said(asked_activity("completed"), w, session) == "I pushed box3 1.0 m north.");
  w.restore(between);  // as the dialog's undo does
  CHECK(said(asked_activity("completed"), w, session) == "I pushed box1 1.0 m north.");
  // The next command drops the entry that was taken back.
  REQUIRE(said(push_north("box1"), w, session) == "OK, I pushed box1 1.0 m north.");
  CHECK(session.carried.size() == 2);
}

TEST_CASE("how far: the gap between footprints, of the robot spoken to too", "[solver][distance]") {
  world::SimWorld w = default_world();
  solver::Session session;
  CHECK(said(how_far(box("box1"), box("box2")), w, session) == "box1 is 5.0 m from box2.");
  CHECK(said(how_far(hearer(), box("box1")), w, session) == "I am 2.6 m from box1.");
  json addressed = how_far(hearer(), box("box3"));
  addressed["addressee"] = robot("robot2");
  CHECK(said(addressed, w, session) == "I am 6.4 m from box3.");
  CHECK(said(how_far(box("box4"), hearer()), w, session) == "box4 is 2.6 m from robot1.");
}

TEST_CASE("closest_to and farthest_from pick among the objects described", "[solver][distance]") {
  world::SimWorld w = default_world();
  solver::Session session;
  const auto which = [](const char* relation, const json& landmark) {
    json predication{{"protagonist", {{"type", "box"}, {"givenness", "wh"}}},
                     {"relation", {{"relation", relation}, {"object", landmark}}}};
    json query{{"specific_wh", "which"}, {"predication", predication}};
    return json{{"predicate_type", "query"}, {"return_type", "object_list"}, {"query", query}};
  };
  CHECK(said(which("closest_to", box("box2")), w, session) == "box4.");
  CHECK(said(which("farthest_from", box("box4")), w, session) == "box3.");
  // A tie keeps both: box1 and box3 are as far from robot1.
  CHECK(said(which("closest_to", hearer()), w, session) == "box1 and box3.");
  // As a description: "push the box closest to box2 south" pushes box4.
  json push{{"predicate_type", "command"},
            {"return_type", "error_descriptor"},
            {"process",
             {{"kind", "caused_motion"},
              {"action", "push"},
              {"acted_upon",
               {{"type", "box"},
                {"givenness", "definite"},
                {"location", {{"relation", "closest_to"}, {"object", box("box2")}}}}},
              {"heading", "south"}}}};
  CHECK(said(push, w, session) == "OK, I pushed the box closest to box2 1.0 m south.");
  CHECK(w.pose("box4")->y == Approx(0.2).margin(0.1));
}
