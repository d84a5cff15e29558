// Discourse state: pronouns resolve to the most recent agreeing and semantically compatible
// referent, the anaphoric "one" takes its antecedent's category and as many qualifiers as
// make it unique, and a fragment answer completes a pending clarification.
#include <catch2/catch.hpp>

#include "construe/specializer/discourse.hpp"
#include "support/tables.hpp"

using construe::Discourse;
using nlohmann::json;

namespace {

// The robot templates' discourse words (grammars/robot/robot.templates, map discourse).
const construe::TaskWords& robot_words() {
  static const construe::TaskWords words{"object", {"color", "size", "location", "degree"}, {}};
  return words;
}

const construe::Table* ontology_table() {
  static std::optional<construe::Table> table = []() -> std::optional<construe::Table> {
    if (construe::testing::icsi_dir().empty()) return std::nullopt;
    return construe::testing::compile_table(construe::testing::icsi_dir() + "/compRobots.prefs");
  }();
  return table ? &*table : nullptr;
}

json box(const char* color, const char* size = nullptr) {
  json b{{"type", "box"}, {"givenness", "definite"}, {"number", "singular"}, {"color", color}};
  if (size) b["size"] = size;
  return b;
}

json push(json object) {
  return json{{"predicate_type", "command"},
              {"return_type", "error_descriptor"},
              {"process",
               {{"kind", "caused_motion"}, {"action", "push"}, {"acted_upon", std::move(object)}}}};
}

// A world of two red boxes, one small, and a blue one: which descriptors fit.
std::vector<std::string> two_red_boxes(const construe::request::ObjectDescriptor& d) {
  std::vector<std::string> out;
  struct Obj {
    const char *name, *color, *size;
  };
  for (Obj o :
       {Obj{"box3", "red", "big"}, Obj{"box4", "red", "small"}, Obj{"box1", "blue", "big"}}) {
    if (d.color && *d.color != o.color) continue;
    if (d.size && construe::request::name(*d.size) != o.size) continue;
    out.emplace_back(o.name);
  }
  return out;
}

}  // namespace

TEST_CASE("a pronoun resolves to the most recent agreeing referent", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) {
    WARN("../shared/ecg-grammars is absent: skipping the discourse tests (they use its ontology)");
    return;
  }
  Discourse d(*t, robot_words());
  d.resolve(push(box("green")));
  d.resolve(push(box("blue")));
  json it{{"pronoun", "it"}, {"number", "singular"}};
  json n = d.resolve(push(it));
  CHECK(n["process"]["acted_upon"]["color"] == "blue");
  CHECK(n["process"]["acted_upon"]["pronoun"] == "it");
  json them{{"pronoun", "them"}, {"number", "plural"}};
  json boxes{{"type", "box"}, {"number", "plural"}, {"color", "red"}};
  d.resolve(push(boxes));
  d.resolve(push(box("green")));
  json m = d.resolve(push(them));
  CHECK(m["process"]["acted_upon"]["number"] == "plural");
  CHECK(m["process"]["acted_upon"]["color"] == "red");
}

TEST_CASE("a semantically incompatible nearer referent is skipped", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  d.resolve(push(box("blue")));
  json robot{{"type", "robot"}, {"referent", "robot2"}, {"number", "singular"}};
  d.resolve(
      json{{"predicate_type", "command"},
           {"return_type", "error_descriptor"},
           {"process", {{"kind", "motion"}, {"goal", {{"relation", "at"}, {"object", robot}}}}}});
  json it{{"pronoun", "it"}, {"number", "singular"}, {"_accepts", "@box"}};
  json n = d.resolve(push(it));
  CHECK(n["process"]["acted_upon"]["type"] == "box");
  CHECK(n["process"]["acted_upon"]["color"] == "blue");
  CHECK_FALSE(n["process"]["acted_upon"].contains("_accepts"));
}

TEST_CASE("a landmark is mentioned before the description it is part of", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  json near_green = box("red");
  near_green.erase("color");
  near_green["location"] = {{"relation", "near"}, {"object", box("green")}};
  json cond{{"predicate_type", "conditional"},
            {"return_type", "error_descriptor"},
            {"condition",
             {{"protagonist", near_green}, {"property", {{"name", "color"}, {"value", "red"}}}}},
            {"process",
             {{"kind", "caused_motion"},
              {"action", "push"},
              {"acted_upon", {{"pronoun", "it"}, {"number", "singular"}}}}}};
  json n = d.resolve(cond);
  CHECK(n["process"]["acted_upon"]["location"]["relation"] == "near");
  CHECK(n["process"]["acted_upon"]["location"]["object"]["color"] == "green");
}

TEST_CASE(
    "the anaphoric one takes the antecedent's category and the qualifiers that make it unique",
    "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  construe::ReferenceQuery world = two_red_boxes;
  Discourse d(*t, robot_words());
  d.resolve(push(box("red")));
  json one{{"anaphoric_one", true}, {"size", "small"}, {"givenness", "definite"}};
  json n = d.resolve(push(one), &world);
  CHECK(n["process"]["acted_upon"]["type"] == "box");
  CHECK(n["process"]["acted_upon"]["size"] == "small");
  CHECK(world(construe::request::object_from_json(n["process"]["acted_upon"], "").value()).size() ==
        1);

  Discourse no_world(*t, robot_words());
  no_world.resolve(push(box("red")));
  json m = no_world.resolve(push(one));
  CHECK(m["process"]["acted_upon"]["color"] == "red");  // without a world: every qualifier
}

TEST_CASE("a clarification fragment passes through for the solver; remember() records the answer",
          "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  d.resolve(push(box("green")));
  json answer{{"predicate_type", "fragment"},
              {"return_type", "none"},
              {"fragment", {{"anaphoric_one", true}, {"size", "small"}, {"_gender", "x"}}}};
  json n = d.resolve(answer);
  CHECK(n["fragment"]["anaphoric_one"] == true);  // the solver resolves it against its candidates
  CHECK(n["fragment"]["type"] == "object");       // the most general type, which the solver narrows
  CHECK_FALSE(n["fragment"].contains("_gender"));
  d.remember(push(box("red", "small")));
  json it{{"pronoun", "it"}, {"number", "singular"}};
  json m = d.resolve(push(it));
  CHECK(m["process"]["acted_upon"]["size"] == "small");
  CHECK(m["process"]["acted_upon"]["color"] == "red");
}

TEST_CASE("the robot spoken to is no referent for 'it'", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  const json robot1{{"type", "robot"}, {"referent", "robot1"}, {"number", "singular"}};
  json command = push(box("blue"));
  command["addressee"] = robot1;
  command["process"]["protagonist"] = robot1;
  d.resolve(command);
  json n = d.resolve(push(json{{"pronoun", "it"}, {"number", "singular"}}));
  CHECK(n["process"]["acted_upon"]["type"] == "box");
  CHECK(n["process"]["acted_upon"]["color"] == "blue");
  // Nor is a group spoken to: "where is the green box?" "Robot1 and Robot2, move north!"
  // "push it".
  d.resolve(json{
      {"predicate_type", "query"},
      {"return_type", "location"},
      {"query", {{"specific_wh", "where"}, {"predication", {{"protagonist", box("green")}}}}}});
  d.resolve(
      json{{"predicate_type", "command"},
           {"return_type", "error_descriptor"},
           {"addressee", json::array({robot1, json{{"type", "robot"}, {"referent", "robot2"}}})},
           {"process", {{"kind", "motion"}, {"action", "move"}, {"heading", "north"}}}});
  json g = d.resolve(push(json{{"pronoun", "it"}, {"number", "singular"}}));
  CHECK(g["process"]["acted_upon"]["color"] == "green");
  // A robot mentioned otherwise (the goal of a motion) is one.
  d.resolve(
      json{{"predicate_type", "command"},
           {"return_type", "error_descriptor"},
           {"process", {{"kind", "motion"}, {"goal", {{"relation", "at"}, {"object", robot1}}}}}});
  json m = d.resolve(push(json{{"pronoun", "it"}, {"number", "singular"}}));
  CHECK(m["process"]["acted_upon"]["referent"] == "robot1");
}

TEST_CASE("'them' after a which-question means what the question said of its protagonist",
          "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  const json boxes{{"type", "box"}, {"givenness", "wh"}, {"number", "plural"}};
  d.resolve(
      json{{"predicate_type", "query"},
           {"return_type", "object_list"},
           {"query",
            {{"specific_wh", "which"},
             {"predication",
              {{"protagonist", boxes}, {"property", {{"name", "color"}, {"value", "red"}}}}}}}});
  json n = d.resolve(push(json{{"pronoun", "them"}, {"number", "plural"}}));
  CHECK(n["process"]["acted_upon"]["color"] == "red");
  CHECK(n["process"]["acted_upon"]["givenness"] == "definite");
  d.resolve(json{{"predicate_type", "query"},
                 {"return_type", "count"},
                 {"query",
                  {{"specific_wh", "how_many"},
                   {"predication",
                    {{"protagonist", boxes},
                     {"relation", {{"relation", "near"}, {"object", box("green")}}}}}}}});
  json m = d.resolve(push(json{{"pronoun", "them"}, {"number", "plural"}}));
  CHECK(m["process"]["acted_upon"]["location"]["relation"] == "near");
  CHECK(m["process"]["acted_upon"]["location"]["object"]["color"] == "green");
  CHECK_FALSE(m["process"]["acted_upon"].contains("color"));
}

TEST_CASE("a grounded antecedent makes the pronoun name the object found, not where it was",
          "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  json near_green{
      {"type", "box"}, {"givenness", "definite"}, {"number", "singular"}, {"color", "red"}};
  near_green["location"] = {{"relation", "near"}, {"object", box("green")}};
  d.resolve(push(near_green));
  d.ground("/process/acted_upon", "box4");
  d.ground("/process/nothing_here", "box9");  // ignored
  json n = d.resolve(push(json{{"pronoun", "it"}, {"number", "singular"}}));
  const json& it = n["process"]["acted_upon"];
  CHECK(it["referent"] == "box4");
  CHECK(it["color"] == "red");
  CHECK(it["givenness"] == "definite");
  CHECK_FALSE(it.contains("location"));
  CHECK_FALSE(it.contains("_object"));
  // The pronoun's own mention stays grounded for the next one.
  json m = d.resolve(push(json{{"pronoun", "it"}, {"number", "singular"}}));
  CHECK(m["process"]["acted_upon"]["referent"] == "box4");
}

TEST_CASE("'one' takes the category of a named antecedent but not its name", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  d.resolve(push(json{
      {"type", "box"}, {"givenness", "definite"}, {"number", "singular"}, {"referent", "box1"}}));
  json one{{"type", "object"}, {"anaphoric_one", true}, {"size", "big"}, {"number", "singular"}};
  json n = d.resolve(push(one));
  CHECK(n["process"]["acted_upon"]["type"] == "box");
  CHECK_FALSE(n["process"]["acted_upon"].contains("referent"));
}

TEST_CASE("clear() forgets every referent, and grounding after it is harmless", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  d.resolve(push(box("blue")));
  d.ground("/process/acted_upon", "box1");
  d.clear();
  CHECK(d.referents().empty());
  d.ground("/process/acted_upon", "box1");
  d.resolve(push(box("green")));
  d.ground("/process/acted_upon", "box2");
  json n = d.resolve(push(json{{"pronoun", "it"}, {"number", "singular"}}));
  CHECK(n["process"]["acted_upon"]["referent"] == "box2");
  CHECK(n["process"]["acted_upon"]["color"] == "green");
}

TEST_CASE("'them' after a group is its members, as they were grounded", "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t, robot_words());
  const json box1{
      {"type", "box"}, {"givenness", "definite"}, {"number", "singular"}, {"referent", "box1"}};
  json group = push(json::array({box1, box("red", "small")}));
  d.resolve(group);
  d.ground("/process/acted_upon/1", "box4");
  json n = d.resolve(push(json{{"pronoun", "them"}, {"number", "plural"}, {"_accepts", "@box"}}));
  const json& them = n["process"]["acted_upon"];
  REQUIRE(them.is_array());
  REQUIRE(them.size() == 2);
  CHECK(them[0]["referent"] == "box1");
  CHECK(them[1]["referent"] == "box4");
  CHECK(them[1]["color"] == "red");
  CHECK_FALSE(them[1].contains("_accepts"));
  // The mention of 'them' is the group again.
  json again = d.resolve(push(json{{"pronoun", "them"}, {"number", "plural"}}));
  CHECK(again["process"]["acted_upon"].size() == 2);
}
