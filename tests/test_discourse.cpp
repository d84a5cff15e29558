// Discourse state: pronouns resolve to the most recent agreeing and semantically compatible
// referent, the anaphoric "one" takes its antecedent's category and as many qualifiers as
// make it unique, and a fragment answer completes a pending clarification.
#include <catch2/catch.hpp>

#include "specializer/discourse.hpp"
#include "support/tables.hpp"

using construe::Discourse;
using nlohmann::json;

namespace {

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
  return json{{"predicate_type", "command"}, {"return_type", "error_descriptor"},
              {"process", {{"kind", "caused_motion"}, {"action", "push"}, {"acted_upon", std::move(object)}}}};
}

// A world of two red boxes, one small, and a blue one: which descriptors fit.
std::vector<std::string> two_red_boxes(const json& d) {
  std::vector<std::string> out;
  struct Obj {
    const char *name, *color, *size;
  };
  for (Obj o : {Obj{"box3", "red", "big"}, Obj{"box4", "red", "small"}, Obj{"box1", "blue", "big"}}) {
    if (d.contains("color") && d["color"] != o.color) continue;
    if (d.contains("size") && d["size"] != o.size) continue;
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
  Discourse d(*t);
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
  Discourse d(*t);
  d.resolve(push(box("blue")));
  json robot{{"type", "robot"}, {"referent", "robot2"}, {"number", "singular"}};
  d.resolve(json{{"predicate_type", "command"}, {"return_type", "error_descriptor"},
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
  Discourse d(*t);
  json near_green = box("red");
  near_green.erase("color");
  near_green["location"] = {{"relation", "near"}, {"object", box("green")}};
  json cond{{"predicate_type", "conditional"}, {"return_type", "error_descriptor"},
            {"condition", {{"protagonist", near_green}, {"property", {{"name", "color"}, {"value", "red"}}}}},
            {"process", {{"kind", "caused_motion"}, {"action", "push"},
                         {"acted_upon", {{"pronoun", "it"}, {"number", "singular"}}}}}};
  json n = d.resolve(cond);
  CHECK(n["process"]["acted_upon"]["location"]["relation"] == "near");
  CHECK(n["process"]["acted_upon"]["location"]["object"]["color"] == "green");
}

TEST_CASE("the anaphoric one takes the antecedent's category and the qualifiers that make it unique",
          "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  construe::ReferenceQuery world = two_red_boxes;
  Discourse d(*t);
  d.resolve(push(box("red")));
  json one{{"anaphoric_one", true}, {"size", "small"}, {"givenness", "definite"}};
  json n = d.resolve(push(one), &world);
  CHECK(n["process"]["acted_upon"]["type"] == "box");
  CHECK(n["process"]["acted_upon"]["size"] == "small");
  CHECK(world(n["process"]["acted_upon"]).size() == 1);

  Discourse no_world(*t);
  no_world.resolve(push(box("red")));
  json m = no_world.resolve(push(one));
  CHECK(m["process"]["acted_upon"]["color"] == "red");  // without a world: every qualifier
}

TEST_CASE("a clarification fragment passes through for the solver; remember() records the answer",
          "[discourse]") {
  const construe::Table* t = ontology_table();
  if (!t) return;
  Discourse d(*t);
  d.resolve(push(box("green")));
  json answer{{"predicate_type", "fragment"}, {"return_type", "none"},
              {"fragment", {{"anaphoric_one", true}, {"size", "small"}, {"_gender", "x"}}}};
  json n = d.resolve(answer);
  CHECK(n["fragment"]["anaphoric_one"] == true);  // the solver resolves it against its candidates
  CHECK(n["fragment"]["type"] == "object");  // the most general type, which the solver narrows
  CHECK_FALSE(n["fragment"].contains("_gender"));
  d.remember(push(box("red", "small")));
  json it{{"pronoun", "it"}, {"number", "singular"}};
  json m = d.resolve(push(it));
  CHECK(m["process"]["acted_upon"]["size"] == "small");
  CHECK(m["process"]["acted_upon"]["color"] == "red");
}
