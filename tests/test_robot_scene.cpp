// Pictures of the room (apps/robot scene_svg) and the tracks they draw (robot/recorder): the
// SVG of a known world is well-formed XML with one element per object where the object is,
// north up; tracks follow what the world did, including the solver's restores.
#include <catch2/catch.hpp>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <filesystem>
#include <sstream>

#include "construe/robot/recorder.hpp"
#include "construe/robot/scene_svg.hpp"
#include "construe/robot/world_views.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "test_reply_support.hpp"

using namespace construe;
namespace pt = boost::property_tree;

namespace {

std::unique_ptr<world::SimWorld> small_world() {
  auto spec = world::load_world(std::filesystem::path(CONSTRUE_SOURCE_DIR) / "tests" / "data" /
                                "dialog" / "small-world.json");
  REQUIRE(spec);
  auto sim = world::SimWorld::create(spec.value());
  REQUIRE(sim);
  return std::make_unique<world::SimWorld>(std::move(sim).value());
}

pt::ptree parse(const std::string& svg) {
  std::istringstream in(svg);
  pt::ptree tree;
  pt::read_xml(in, tree);  // throws on malformed XML
  return tree;
}

// Every element named `tag` anywhere below `node`, in document order.
void collect(const pt::ptree& node, const std::string& tag, std::vector<const pt::ptree*>& out) {
  for (const auto& [name, child] : node) {
    if (name == tag) out.push_back(&child);
    if (name != "<xmlattr>") collect(child, tag, out);
  }
}

std::string attr(const pt::ptree& e, const std::string& name) {
  return e.get<std::string>("<xmlattr>." + name, "");
}

struct Translate {
  double x = 0, y = 0, rotate = 0;
};

Translate transform_of(const pt::ptree& e) {
  Translate t;
  std::istringstream in(attr(e, "transform"));
  std::string word;
  std::getline(in, word, '(');
  in >> t.x >> t.y;
  std::getline(in, word, '(');
  in >> t.rotate;
  return t;
}

// The picture's frame, read back from the walls: pixels per metre and the room's corner.
struct Walls {
  double x0, y0, width, height;
};

Walls walls_of(const pt::ptree& svg) {
  std::vector<const pt::ptree*> rects;
  collect(svg, "rect", rects);
  for (const pt::ptree* r : rects) {
    if (attr(*r, "class") == "walls") {
      return {std::stod(attr(*r, "x")), std::stod(attr(*r, "y")), std::stod(attr(*r, "width")),
              std::stod(attr(*r, "height"))};
    }
  }
  FAIL("no walls in the picture");
  return {};
}

}  // namespace

TEST_CASE("scene SVG: well-formed XML with one element per object at its place, north up",
          "[robot][svg]") {
  auto w = small_world();
  const std::string svg =
      robot::scene_svg(w->room(), w->objects(), {}, {"Turn 1 · you: <push> & \"go\"", "ok", {}});
  const pt::ptree tree = parse(svg);
  const Walls walls = walls_of(tree);
  const world::Room& room = w->room();
  const double scale = walls.width / (room.max_x - room.min_x);
  CHECK(walls.height / (room.max_y - room.min_y) == Approx(scale));  // square metres

  std::vector<const pt::ptree*> groups, objects;
  collect(tree, "g", groups);
  for (const pt::ptree* g : groups) {
    if (attr(*g, "class").rfind("object ", 0) == 0) objects.push_back(g);
  }
  const std::vector<world::ObjectInfo> infos = w->objects();
  REQUIRE(objects.size() == infos.size());
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const world::ObjectInfo& o = infos[i];
    const pt::ptree& g = *objects[i];
    INFO(o.name);
    CHECK(attr(g, "data-name") == o.name);
    CHECK(attr(g, "class") == (o.body == world::BodyKind::robot ? "object robot" : "object box"));
    CHECK(std::stod(attr(g, "data-x")) == Approx(o.pose.x).margin(1e-3));
    CHECK(std::stod(attr(g, "data-y")) == Approx(o.pose.y).margin(1e-3));
    const Translate t = transform_of(g);
    CHECK(t.x == Approx(walls.x0 + (o.pose.x - room.min_x) * scale).margin(0.1));
    CHECK(t.y == Approx(walls.y0 + (room.max_y - o.pose.y) * scale).margin(0.1));  // north up
    CHECK(t.rotate == Approx(-world::degrees(o.pose.yaw)).margin(0.1));  // screen y points down
    const pt::ptree& rect = g.get_child("rect");
    CHECK(std::stod(attr(rect, "width")) == Approx(o.size * scale).margin(0.1));
  }
  // Colours: the colour word picks the fill, an unknown word a neutral one.
  CHECK(attr(objects[1]->get_child("rect"), "fill") == robot::fill_colour("blue"));
  CHECK(attr(objects[3]->get_child("rect"), "fill") == robot::fill_colour("no-such-colour"));
  CHECK(robot::fill_colour("blue") != robot::fill_colour("red"));
  // The title is escaped, not markup.
  CHECK(svg.find("&lt;push&gt; &amp; &quot;go&quot;") != std::string::npos);
  // Every object is labelled with its name.
  std::vector<const pt::ptree*> texts;
  collect(tree, "text", texts);
  for (const world::ObjectInfo& o : infos) {
    bool labelled = false;
    for (const pt::ptree* t : texts)
      labelled = labelled || t->data() == o.name;
    CHECK(labelled);
  }
}

TEST_CASE("recorder: tracks of what moved, restores undo what they undo", "[robot][svg]") {
  robot::RecordingWorld rec(small_world());
  CHECK(rec.tracks().empty());
  const world::Snapshot start = rec.snapshot();
  REQUIRE(rec.drive("robot1", 1.0, 0.5).status == world::MotionStatus::reached);
  std::vector<robot::Track> tracks = rec.tracks();
  REQUIRE(tracks.size() == 1);
  CHECK(tracks[0].name == "robot1");
  CHECK(tracks[0].robot);
  REQUIRE(tracks[0].poses.size() == 2);
  CHECK(tracks[0].poses.front().y == Approx(1.0).margin(0.01));
  CHECK(tracks[0].poses.back().y == Approx(2.0).margin(0.05));  // it faces north

  // A plan tried and given up: the drive after the snapshot leaves no trace.
  const world::Snapshot mid = rec.snapshot();
  rec.drive("robot1", 0.5, 0.5);
  rec.restore(mid);
  tracks = rec.tracks();
  REQUIRE(tracks.size() == 1);
  CHECK(tracks[0].poses.back().y == Approx(2.0).margin(0.05));
  // Back to before the turn (undo): nothing moved.
  rec.restore(start);
  CHECK(rec.tracks().empty());

  // The picture draws the path of what moved, and only that.
  rec.begin_turn();
  rec.drive("robot1", 0.8, 0.5);
  const std::string svg = robot::scene_svg(rec.room(), rec.objects(), rec.tracks(), {});
  const pt::ptree tree = parse(svg);
  std::vector<const pt::ptree*> lines;
  collect(tree, "polyline", lines);
  REQUIRE(lines.size() == 1);
  CHECK(attr(*lines[0], "class") == "path");
  CHECK(attr(*lines[0], "data-name") == "robot1");
}

TEST_CASE("world table and headings", "[robot]") {
  auto w = small_world();
  const std::string table = robot::world_table(w->objects(), testing::english());
  CHECK(table.find("box2      box     yellow  0.40   1.50    3.00    30° (northeast)") !=
        std::string::npos);
  CHECK(table.find("robot1    robot   grey    0.50   0.00    1.00    90° (north)") !=
        std::string::npos);
  CHECK(robot::heading_text(world::radians(-90), testing::english()) == "270° (south)");
  CHECK(robot::heading_text(world::radians(181), testing::english()) == "181° (west)");
  CHECK(robot::heading_text(world::radians(40), testing::spanish()) == "40° (noreste)");
  CHECK(robot::heading_text(world::radians(40), reply::Replies{}) == "40°");
}
