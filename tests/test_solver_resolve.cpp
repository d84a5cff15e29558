// Descriptor resolution on the default scene: types, colours, sizes, superlatives,
// referents, spatial relations, givenness. No simulation is needed: the scene is the
// world file's objects as they stand.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "construe/solver/reference_query.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "resolve.hpp"
#include "spatial.hpp"
#include "test_reply_support.hpp"

using namespace construe::solver;
using construe::world::ObjectInfo;
using nlohmann::json;

namespace {

std::vector<ObjectInfo> default_objects() {
  auto spec = construe::world::load_world(std::filesystem::path(CONSTRUE_SOURCE_DIR) /
                                          "corpora/worlds/default.json");
  REQUIRE(spec.has_value());
  std::vector<ObjectInfo> out;
  for (const auto& o : spec.value().objects)
    out.push_back({o.name, o.type, o.color, o.body, o.size, o.mass, o.pose});
  return out;
}

// The robot ontology's general types, as an oracle: every type is an object and an entity.
bool robot_isa(std::string_view sub, std::string_view super) {
  return sub == super || super == "object" || super == "entity";
}

Scene default_scene() {
  Scene s;
  s.isa = robot_isa;
  s.objects = default_objects();
  s.viewer = {0.0, 0.0};  // robot1
  return s;
}

ObjectDescriptor desc(const json& j) {
  auto d = construe::request::object_from_json(j, "/d");
  REQUIRE(d.has_value());
  return d.value();
}

// Names resolve() gives, or "?" when it does not resolve to objects.
std::vector<std::string> names(const Found& f, const Scene& s) {
  std::vector<std::string> out;
  if (const auto* m = std::get_if<Matches>(&f)) {
    for (std::size_t i : m->objects)
      out.push_back(s.objects[i].name);
  } else {
    out.emplace_back("?");
  }
  return out;
}

std::vector<std::string> resolve_names(const json& j, const Scene& s = default_scene()) {
  std::mt19937_64 rng(1);
  return names(resolve(desc(j), s, rng), s);
}

using Names = std::vector<std::string>;

}  // namespace

TEST_CASE("type, colour and referent pick objects", "[solver][resolve]") {
  CHECK(resolve_names({{"type", "box"}, {"givenness", "definite"}, {"color", "green"}}) ==
        Names{"box2"});
  CHECK(resolve_names({{"type", "box"}, {"number", "plural"}, {"color", "red"}}) ==
        Names{"box3", "box4"});
  CHECK(resolve_names({{"type", "box"}, {"referent", "BOX3"}}) == Names{"box3"});
  CHECK(resolve_names({{"type", "robot"}, {"number", "plural"}}) == Names{"robot1", "robot2"});
  CHECK(resolve_names({{"type", "object"}, {"number", "plural"}}).size() == 6);
  CHECK(resolve_names({{"type", "entity"}, {"referent", "robot2"}}) == Names{"robot2"});
}

TEST_CASE("big and small are relative to the objects of the type", "[solver][resolve]") {
  CHECK(resolve_names({{"type", "box"}, {"size", "small"}}) == Names{"box4"});
  CHECK(resolve_names({{"type", "box"}, {"size", "big"}, {"number", "plural"}}) ==
        Names{"box1", "box2", "box3"});
  CHECK(resolve_names({{"type", "box"}, {"size", "small"}, {"degree", "superlative"}}) ==
        Names{"box4"});
  CHECK(resolve_names({{"type", "box"}, {"size", "big"}, {"color", "red"}}) == Names{"box3"});
  // Robots all have one size: the absolute threshold decides (0.5 m is small).
  CHECK(resolve_names({{"type", "robot"}, {"size", "small"}, {"number", "plural"}}) ==
        Names{"robot1", "robot2"});
  // Relative to every object, the robots and box4 are the small ones.
  CHECK(resolve_names({{"type", "object"}, {"size", "small"}, {"number", "plural"}}) ==
        Names{"robot1", "robot2", "box4"});
}

TEST_CASE("big and small compare what the rest of the description picks out", "[solver][resolve]") {
  // Boxes of 1.2, 0.8, 0.5 and 0.4 m: against every box the 0.8 m one is neither big nor
  // small, but of the two yellow ones it is the big one.
  Scene s;
  auto box = [](const char* name, const char* color, double side, double x) {
    ObjectInfo o;
    o.name = name;
    o.type = "box";
    o.color = color;
    o.size = side;
    o.pose.x = x;
    return o;
  };
  s.objects = {box("b1", "yellow", 0.8, 0.0), box("b2", "yellow", 0.4, 2.0),
               box("b3", "green", 1.2, 4.0), box("b4", "blue", 0.5, 6.0)};
  CHECK(resolve_names({{"type", "box"}, {"size", "big"}, {"color", "yellow"}}, s) == Names{"b1"});
  CHECK(resolve_names({{"type", "box"}, {"size", "small"}, {"color", "yellow"}}, s) == Names{"b2"});
  CHECK(resolve_names({{"type", "box"}, {"size", "big"}, {"number", "plural"}}, s) == Names{"b3"});
  // A clarified description keeps that comparison class when the name is added.
  CHECK(resolve_names({{"type", "box"}, {"size", "big"}, {"color", "yellow"}, {"referent", "b1"}},
                      s) == Names{"b1"});
  // One candidate alone is no comparison class: the type decides.
  CHECK(resolve_names({{"type", "box"}, {"size", "big"}, {"color", "green"}}, s) == Names{"b3"});
  CHECK(resolve_names({{"type", "box"}, {"size", "small"}, {"color", "green"}}, s) == Names{"?"});
}

TEST_CASE("a definite description that fits several asks which", "[solver][resolve]") {
  std::mt19937_64 rng(1);
  const Scene s = default_scene();
  Found f = resolve(desc({{"type", "box"}, {"givenness", "definite"}, {"color", "red"}}), s, rng);
  REQUIRE(std::holds_alternative<Ambiguous>(f));
  const Ambiguous& a = std::get<Ambiguous>(f);
  CHECK(a.pointer == "/d");
  CHECK(a.candidates == Names{"box3", "box4"});
  CHECK(construe::reply::describe(construe::testing::english(), a.described) == "red box");
  // The biggest box is a three-way tie.
  Found big = resolve(desc({{"type", "box"}, {"size", "big"}, {"degree", "superlative"}}), s, rng);
  REQUIRE(std::holds_alternative<Ambiguous>(big));
  CHECK(std::get<Ambiguous>(big).candidates.size() == 3);
}

TEST_CASE("an indefinite description picks one, reproducibly", "[solver][resolve]") {
  const Scene s = default_scene();
  const ObjectDescriptor d = desc({{"type", "box"}, {"givenness", "indefinite"}});
  std::set<std::string> seen;
  std::mt19937_64 a(7);
  std::mt19937_64 b(7);
  for (int i = 0; i < 40; ++i) {
    const Names na = names(resolve(d, s, a), s);
    const Names nb = names(resolve(d, s, b), s);
    REQUIRE(na.size() == 1);
    CHECK(na == nb);
    seen.insert(na[0]);
  }
  CHECK(seen.size() > 1);  // it does pick at random
}

TEST_CASE("a description nothing fits is unknown, in its own words", "[solver][resolve]") {
  std::mt19937_64 rng(1);
  const Scene s = default_scene();
  Found f = resolve(
      desc({{"type", "box"}, {"givenness", "definite"}, {"color", "green"}, {"size", "small"}}), s,
      rng);
  REQUIRE(std::holds_alternative<Unknown>(f));
  CHECK(construe::reply::describe(construe::testing::english(), std::get<Unknown>(f).described) ==
        "small green box");
  // A landmark that is unknown is the answer.
  Found g = resolve(desc(json::parse(R"({"type": "box", "location": {"relation": "near",
                      "object": {"type": "box", "givenness": "definite", "color": "purple"}}})")),
                    s, rng);
  REQUIRE(std::holds_alternative<Unknown>(g));
  CHECK(construe::reply::describe(construe::testing::english(), std::get<Unknown>(g).described) ==
        "purple box");
}

TEST_CASE("location relations come from the geometry", "[solver][resolve]") {
  const auto near_green = json::parse(R"({"type": "box", "givenness": "definite",
      "location": {"relation": "near", "object": {"type": "box", "givenness": "definite", "color": "green"}}})");
  CHECK(resolve_names(near_green) == Names{"box4"});
  const auto north_of_box3 = json::parse(R"({"type": "box", "number": "plural",
      "location": {"relation": "north_of", "object": {"type": "box", "referent": "box3"}}})");
  CHECK(resolve_names(north_of_box3) == Names{"box1", "box2"});
  // Seen from robot1 at the origin, robot1 itself is in front of box4 (box1 and box3 are
  // in that direction too, but too far away for "in front of").
  const auto in_front = json::parse(R"({"type": "object", "number": "plural",
      "location": {"relation": "in_front_of", "object": {"type": "box", "referent": "box4"}}})");
  CHECK(resolve_names(in_front) == Names{"robot1"});
  const auto between = json::parse(R"({"type": "object", "number": "plural",
      "location": {"relation": "between", "object": {"type": "box", "referent": "box2"},
                   "second_object": {"type": "robot", "referent": "robot2"}}})");
  CHECK(resolve_names(between) == Names{"box4"});
  const auto at =
      json::parse(R"({"type": "box", "location": {"relation": "location", "x": 2.2, "y": -2.1}})");
  CHECK(resolve_names(at) == Names{"box3"});
}

TEST_CASE("relations follow their thresholds", "[solver][resolve]") {
  using construe::world::BodyKind;
  const ObjectInfo l{"l", "box", "", BodyKind::box, 1.0, 1.0, {0, 0, 0}};
  const auto at = [](double x, double y) {
    return ObjectInfo{"o", "box", "", BodyKind::box, 1.0, 1.0, {x, y, 0}};
  };
  const construe::world::Vec2 viewer{-5.0, 0.0};                        // looking east at l
  CHECK(relation_holds(Relation::near, at(2.49, 0), {l}, {}, viewer));  // gap 1.49
  CHECK_FALSE(relation_holds(Relation::near, at(2.51, 0), {l}, {}, viewer));
  CHECK(relation_holds(Relation::next_to, at(1.4, 0), {l}, {}, viewer));  // gap 0.4
  CHECK_FALSE(relation_holds(Relation::next_to, at(1.6, 0), {l}, {}, viewer));
  CHECK(relation_holds(Relation::north_of, at(0.9, 1.0), {l}, {}, viewer));  // 42 degrees
  CHECK_FALSE(relation_holds(Relation::north_of, at(1.1, 1.0), {l}, {}, viewer));
  CHECK(relation_holds(Relation::behind, at(3.0, 0.5), {l}, {}, viewer));
  CHECK(relation_holds(Relation::in_front_of, at(-3.0, 0.5), {l}, {}, viewer));
  CHECK(relation_holds(Relation::left_of, at(0.0, 3.0), {l}, {}, viewer));
  CHECK(relation_holds(Relation::right_of, at(0.0, -3.0), {l}, {}, viewer));
  CHECK_FALSE(relation_holds(Relation::left_of, at(0.0, -3.0), {l}, {}, viewer));
  CHECK(relation_holds(Relation::north_side, at(0.0, 2.0), {l}, {}, viewer));
  CHECK_FALSE(relation_holds(Relation::north_side, at(0.0, 4.0), {l}, {}, viewer));  // too far
  CHECK_FALSE(relation_holds(Relation::near, l, {l}, {}, viewer));  // not near itself
}

TEST_CASE("an injected type oracle supplies subtypes", "[solver][resolve]") {
  Scene s = default_scene();
  s.objects.push_back(
      {"crate1", "crate", "red", construe::world::BodyKind::box, 0.6, 4.0, {4.0, -4.0, 0}});
  CHECK(resolve_names({{"type", "box"}, {"number", "plural"}, {"color", "red"}}, s) ==
        Names{"box3", "box4"});
  s.isa = [](std::string_view sub, std::string_view super) {
    return sub == super || (sub == "crate" && super == "box") || super == "object";
  };
  CHECK(resolve_names({{"type", "box"}, {"number", "plural"}, {"color", "red"}}, s) ==
        Names{"box3", "box4", "crate1"});
  CHECK(resolve_names({{"type", "crate"}, {"number", "plural"}}, s) == Names{"crate1"});
  // Without an ontology a type is only itself: no type name is general to the solver.
  CHECK(default_isa("box", "box"));
  CHECK(default_isa("box", "BOX"));
  CHECK_FALSE(default_isa("box", "object"));
  CHECK_FALSE(default_isa("box", "robot"));
}

TEST_CASE("the reference query returns names only", "[solver][resolve]") {
  auto spec = construe::world::load_world(std::filesystem::path(CONSTRUE_SOURCE_DIR) /
                                          "corpora/worlds/default.json");
  auto sim = construe::world::SimWorld::create(spec.value());
  REQUIRE(sim.has_value());
  const ReferenceQuery typed = make_reference_query(sim.value(), robot_isa);
  // The query of a descriptor's JSON form; an unreadable one fits nothing.
  auto query = [&](const json& j) {
    auto d = construe::request::object_from_json(j, "");
    return d ? typed(d.value()) : Names{};
  };
  CHECK(query({{"type", "box"}, {"color", "red"}}) == Names{"box3", "box4"});
  CHECK(query({{"type", "box"}, {"color", "red"}, {"size", "small"}, {"anaphoric_one", true}}) ==
        Names{"box4"});
  // An ambiguous landmark counts as any of its candidates.
  CHECK(query(json::parse(R"({"type": "object", "location": {"relation": "near",
        "object": {"type": "box", "givenness": "definite", "color": "red"}}})")) == Names{"box2"});
  CHECK(query({{"type", "box"}, {"color", "purple"}}).empty());
  CHECK(query({{"colour", "red"}}).empty());  // unreadable
}
