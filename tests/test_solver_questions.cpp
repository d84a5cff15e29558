// Questions and assertions on the default world, from hand-written n-tuples
// (tests/data/ntuples). Nothing moves when a question is answered.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "construe/solver/solver.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "test_reply_support.hpp"
#include "test_world_support.hpp"

using namespace construe;
using nlohmann::json;

namespace {

using construe::testing::default_world;

json ntuple(const std::string& name) {
  std::ifstream in(std::filesystem::path(CONSTRUE_SOURCE_DIR) / "tests/data/ntuples" /
                   (name + ".json"));
  REQUIRE(in);
  return json::parse(in);
}

// Asks one question of a fresh default world; checks that the world did not change.
solver::Outcome ask(const std::string& name) {
  world::SimWorld w = default_world();
  solver::Session session;
  const double t0 = w.time();
  solver::Outcome o =
      testing::worded(solver::solve(ntuple(name), testing::robot_units(), w, session));
  CHECK(o.actions.empty());
  CHECK(w.time() == t0);
  return o;
}

}  // namespace

TEST_CASE("where is the green box", "[solver][questions]") {
  const solver::Outcome o = ask("where_green_box");
  CHECK(o.status == solver::Status::answered);
  CHECK(o.reply == "The green box is at (-3.0, 3.0).");
  CHECK(o.answer["objects"][0]["name"] == "box2");
  CHECK(o.answer["objects"][0]["x"].get<double>() == -3.0);
}

TEST_CASE("where is the smallest box", "[solver][questions]") {
  const solver::Outcome o = ask("where_smallest_box");
  CHECK(o.reply == "The smallest box is at (-3.0, 1.2).");
}

TEST_CASE("yes/no questions answer with the reason", "[solver][questions]") {
  const std::pair<const char*, const char*> cases[] = {
      {"is_box_near_green_box_red", "Yes, the box near the green box is red."},
      {"is_box1_red", "No, box1 is not red (it is blue)."},
      {"is_box4_small", "Yes, box4 is small."},
      {"is_box1_bigger_than_box4", "Yes, box1 (1.0 m) is bigger than box4 (0.5 m)."},
      {"is_box4_bigger_than_box1", "No, box4 (0.5 m) is not bigger than box1 (1.0 m)."},
      {"is_box4_near_green_box", "Yes, box4 is near the green box (1.1 m apart)."},
      {"is_box1_near_green_box", "No, box1 is not near the green box (5.0 m away)."},
      {"is_robot1_a_box", "No, robot1 is not a box (it is a robot)."},
      {"is_there_a_purple_box", "No, I see no purple box."},
  };
  for (const auto& [name, reply] : cases) {
    INFO(name);
    const solver::Outcome o = ask(name);
    CHECK(o.status == solver::Status::answered);
    CHECK(o.reply == reply);
    CHECK(o.answer["value"].get<bool>() == (std::string(reply).rfind("Yes", 0) == 0));
  }
}

TEST_CASE("which questions list the objects, or none", "[solver][questions]") {
  const std::pair<const char*, std::vector<std::string>> cases[] = {
      {"which_boxes_near_green_box", {"box4"}},
      {"which_boxes_are_red", {"box3", "box4"}},
      {"which_boxes_north_of_box3", {"box1", "box2"}},
      {"which_boxes_near_box3", {}},
  };
  for (const auto& [name, expected] : cases) {
    INFO(name);
    const solver::Outcome o = ask(name);
    CHECK(o.status == solver::Status::answered);
    CHECK(o.answer["objects"].get<std::vector<std::string>>() == expected);
  }
  CHECK(ask("which_boxes_near_green_box").reply == "box4.");
  CHECK(ask("which_boxes_are_red").reply == "box3 and box4.");
  CHECK(ask("which_boxes_near_box3").reply == "None.");
}

TEST_CASE("how many", "[solver][questions]") {
  const solver::Outcome all = ask("how_many_boxes");
  CHECK(all.answer["count"] == 4);
  CHECK(all.reply == "There are 4.");
  CHECK(ask("how_many_red_boxes").answer["count"] == 2);
}

TEST_CASE("what colour, and assertions", "[solver][questions]") {
  const solver::Outcome what = ask("what_color_is_box_near_green_box");
  CHECK(what.reply == "The box near the green box is red.");
  CHECK(what.answer["objects"][0]["color"] == "red");
  const solver::Outcome said = ask("assert_small_box_near_green_box");
  CHECK(said.status == solver::Status::answered);
  CHECK(said.answer["value"] == true);
}

TEST_CASE("an ambiguous question asks back", "[solver][questions]") {
  const solver::Outcome o = ask("where_red_box");
  CHECK(o.status == solver::Status::clarify);
  CHECK(o.reply == "Which red box do you mean: box3 or box4?");
  REQUIRE(o.pending);
  CHECK(o.pending->pointer == "/query/predication/protagonist");
  CHECK(o.pending->candidates == std::vector<std::string>{"box3", "box4"});
  CHECK(construe::request::to_json(o.pending->request) ==
        construe::request::to_json(construe::request::from_json(ntuple("where_red_box")).value()));
  const solver::Outcome landmark = ask("which_boxes_near_red_box");
  CHECK(landmark.status == solver::Status::clarify);
  REQUIRE(landmark.pending);
  CHECK(landmark.pending->pointer == "/query/predication/relation/object");
  CHECK(ask("where_biggest_box").pending->candidates.size() == 3);
}

TEST_CASE("the outcome record has every field", "[solver][questions]") {
  const json record = solver::to_json(ask("where_green_box"));
  for (const char* key : {"reply", "status", "ntuple", "actions", "world", "answer"}) {
    CHECK(record.contains(key));
  }
  CHECK(record["status"] == "answered");
  REQUIRE(record["world"]["objects"].size() == 6);
  const json& first = record["world"]["objects"][0];
  for (const char* key : {"name", "type", "color", "size", "x", "y", "yaw"})
    CHECK(first.contains(key));
}

TEST_CASE("a what-size question asks which box, or gives the size", "[solver][questions]") {
  const solver::Outcome o = ask("what_size_red_box");
  CHECK(o.status == solver::Status::clarify);
  CHECK(o.reply == "Which red box do you mean: box3 or box4?");
}

TEST_CASE("an existence question in the plural is answered in the plural", "[solver][questions]") {
  const solver::Outcome o = ask("are_there_red_boxes");
  CHECK(o.status == solver::Status::answered);
  CHECK(o.reply == "Yes, there are 2 red boxes.");
  CHECK(o.answer["value"] == true);
}

TEST_CASE("which-questions compare sizes among what the question is about", "[solver][questions]") {
  auto spec = world::load_world(std::filesystem::path(CONSTRUE_SOURCE_DIR) /
                                "tests/data/worlds/sizes.json");
  REQUIRE(spec.has_value());
  world::SimWorld w = world::SimWorld::create(spec.value()).value();
  solver::Session session;
  // The biggest blue box is b1, though the red one is bigger still.
  const solver::Outcome biggest = testing::worded(
      solver::solve(ntuple("which_blue_box_biggest"), testing::robot_units(), w, session));
  CHECK(biggest.reply == "b1.");
  json small = ntuple("which_blue_box_biggest");
  small["query"]["predication"]["property"] = {{"name", "size"}, {"value", "small"}};
  // Among the blue boxes (0.8 and 0.6 m) the 0.6 m one is small; among all it is too.
  CHECK(testing::worded(solver::solve(small, testing::robot_units(), w, session)).reply == "b2.");
  small["query"]["predication"]["property"]["value"] = "big";
  // b1 (0.8 m) is big among the blue boxes, though not among all boxes (midpoint 0.9 m).
  CHECK(testing::worded(solver::solve(small, testing::robot_units(), w, session)).reply == "b1.");
}
