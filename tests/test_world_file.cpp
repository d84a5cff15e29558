// World files: the default world, a corpus of defective files with their expected errors,
// and the line numbers behind those errors.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "construe/world/located_json.hpp"
#include "construe/world/world_file.hpp"

namespace fs = std::filesystem;
using namespace construe::world;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

const ObjectSpec& find(const WorldSpec& w, const std::string& name) {
  for (const ObjectSpec& o : w.objects) {
    if (o.name == name) return o;
  }
  FAIL("no object " << name);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("the default world is the seed scene", "[world][file]") {
  auto spec = load_world(fs::path(CONSTRUE_SOURCE_DIR) / "corpora/worlds/default.json");
  REQUIRE(spec.has_value());
  const WorldSpec& w = spec.value();
  CHECK(w.room.min_x == -6.0);
  CHECK(w.room.max_x == 6.0);
  CHECK(w.room.min_y == -6.0);
  CHECK(w.room.max_y == 6.0);
  REQUIRE(w.objects.size() == 6);
  struct Expected {
    const char* name;
    const char* type;
    const char* color;
    double size, mass, x, y;
    BodyKind body;
  };
  const Expected expected[] = {
      {"robot1", "robot", "grey", 0.5, 20.0, 0.0, 0.0, BodyKind::robot},
      {"robot2", "robot", "grey", 0.5, 20.0, -5.0, -5.0, BodyKind::robot},
      {"box1", "box", "blue", 1.0, 8.0, 3.0, 2.0, BodyKind::box},
      {"box2", "box", "green", 1.0, 8.0, -3.0, 3.0, BodyKind::box},
      {"box3", "box", "red", 1.0, 10.0, 2.0, -3.0, BodyKind::box},
      {"box4", "box", "red", 0.5, 3.0, -3.0, 1.2, BodyKind::box},
  };
  for (const Expected& e : expected) {
    const ObjectSpec& o = find(w, e.name);
    CHECK(o.type == e.type);
    CHECK(o.color == e.color);
    CHECK(o.size == e.size);
    CHECK(o.mass == e.mass);
    CHECK(o.pose.x == e.x);
    CHECK(o.pose.y == e.y);
    CHECK(o.pose.yaw == 0.0);
    CHECK(o.body == e.body);
  }
}

TEST_CASE("the default world is found beside the binaries", "[world][file]") {
  const fs::path built = default_world_path(fs::path(CONSTRUE_BINARY_DIR) / "bin");
  CHECK(fs::exists(built));
  CHECK(built.lexically_normal() ==
        (fs::path(CONSTRUE_BINARY_DIR) / "share/worlds/default.json").lexically_normal());
  // Without the build layout it falls back to the source tree.
  CHECK(fs::exists(default_world_path(fs::path("/nonexistent/bin"))));
}

TEST_CASE("every defective world file gets its expected error", "[world][file]") {
  const fs::path dir = fs::path(CONSTRUE_SOURCE_DIR) / "tests/data/worlds_bad";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 30);
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    fs::path expected_file = file;
    expected_file.replace_extension(".expected");
    REQUIRE(fs::exists(expected_file));
    std::string expected = read(expected_file);
    while (!expected.empty() && expected.back() == '\n')
      expected.pop_back();
    auto spec = parse_world(read(file), file.filename().string());
    REQUIRE_FALSE(spec.has_value());
    CHECK(spec.error().text() == expected);
    CHECK(spec.error().line >= 1);
  }
}

TEST_CASE("a world file sets physics, bodies and yaw in degrees", "[world][file]") {
  const std::string text = R"({
  "room": {"min_x": 0, "max_x": 4, "min_y": -1, "max_y": 3},
  "physics": {"floor_friction": 0.25, "robot_max_speed": 1.0},
  "objects": [
    {"name": "r", "type": "robot", "size": 0.4, "x": 1, "y": 1, "yaw": 90},
    {"name": "c", "type": "crate", "color": "brown", "size": 0.6, "mass": 5, "x": 3, "y": 2},
    {"name": "t", "type": "trolley", "body": "robot", "size": 0.5, "mass": 30, "x": 1, "y": 2.2}
  ]
})";
  auto spec = parse_world(text, "inline");
  REQUIRE(spec.has_value());
  const WorldSpec& w = spec.value();
  CHECK(w.physics.floor_friction == 0.25);
  CHECK(w.physics.robot_max_speed == 1.0);
  CHECK(w.physics.contact_friction == Physics{}.contact_friction);
  CHECK(w.objects[0].body == BodyKind::robot);
  CHECK(w.objects[0].mass == w.physics.robot_mass);
  CHECK(w.objects[0].pose.yaw == Approx(kPi / 2));
  CHECK(w.objects[1].body == BodyKind::box);
  CHECK(w.objects[1].color == "brown");
  CHECK(w.objects[2].body == BodyKind::robot);
}

TEST_CASE("JSON pointers map to the lines of their keys and values", "[world][file]") {
  const std::string text =
      "{\n  \"a\": 1,\n  \"b\": [\n    10,\n    {\"c\": true}\n  ],\n  \"d~/\": 2\n}\n";
  auto doc = parse_located_json(text);
  REQUIRE(doc.has_value());
  const LocatedJson& j = doc.value();
  CHECK(j.line_of("") == 1);
  CHECK(j.line_of("/a") == 2);
  CHECK(j.line_of("/b") == 3);
  CHECK(j.line_of("/b/0") == 4);
  CHECK(j.line_of("/b/1") == 5);
  CHECK(j.line_of("/b/1/c") == 5);
  CHECK(j.line_of("/d~0~1") == 7);
  CHECK(j.line_of("/b/1/missing") == 5);  // falls back to the parent
  auto bad = parse_located_json("{\n  \"a\": 1\n  \"b\": 2\n}");
  REQUIRE_FALSE(bad.has_value());
  CHECK(bad.error().line == 3);
}

TEST_CASE("check_spec rejects what a file could not say either", "[world][file]") {
  WorldSpec w;
  w.objects.push_back({"a", "box", "", BodyKind::box, 1.0, 5.0, {0, 0, 0}});
  CHECK_FALSE(check_spec(w).has_value());
  w.objects.push_back({"b", "box", "", BodyKind::box, 1.0, 5.0, {1.0, 0, 0}});  // touching
  CHECK_FALSE(check_spec(w).has_value());
  w.objects.back().pose.x = 0.9;
  auto overlap = check_spec(w);
  REQUIRE(overlap.has_value());
  CHECK(overlap->pointer == "/objects/1");
  w.objects.back().pose.x = 2.0;
  w.objects.back().size = std::numeric_limits<double>::quiet_NaN();
  auto nan = check_spec(w);
  REQUIRE(nan.has_value());
  CHECK(nan->pointer == "/objects/1/size");
}
