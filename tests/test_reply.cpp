// The reply stage: outcomes in the words of the English and Spanish reply files
// (grammars/*/ *.replies): descriptions in each language's order and agreement, plurals,
// lists, numbers, pronouns, the person of the verb, and a wording for every outcome kind.
#include <catch2/catch.hpp>

#include "test_reply_support.hpp"

using namespace construe;
using solver::Mention;
using solver::ObjectDescriptor;
using solver::Phrase;
using K = outcome::Kind;

namespace {

ObjectDescriptor box(std::optional<std::string> color = std::nullopt,
                     std::optional<solver::SizeWord> size = std::nullopt,
                     solver::Givenness g = solver::Givenness::definite) {
  ObjectDescriptor d;
  d.type = "box";
  d.color = std::move(color);
  d.size = size;
  d.givenness = g;
  return d;
}

Mention described(const ObjectDescriptor& d, const std::string& name) {
  return {Mention::Form::description, name, d.type, d};
}
Mention pronoun(const std::string& name, const std::string& type = "box") {
  return {Mention::Form::pronoun, name, type, std::nullopt};
}
Mention name(const std::string& n, const std::string& type = "box") {
  return {Mention::Form::name, n, type, std::nullopt};
}

Phrase pushed(Mention object, double distance, solver::Heading h) {
  Phrase p = solver::phrase(K::pushed_by);
  p.object = std::move(object);
  p.distance = distance;
  p.heading = h;
  return p;
}

Phrase with_parts(K k, std::vector<Phrase> parts) {
  Phrase p = solver::phrase(k);
  p.parts = std::move(parts);
  return p;
}

std::string en(const Phrase& p) {
  return reply::render(testing::english(), {p});
}
std::string es(const Phrase& p) {
  return reply::render(testing::spanish(), {p});
}

}  // namespace

TEST_CASE("descriptions follow the language's order and agreement", "[reply]") {
  const ObjectDescriptor small_green = box("green", solver::SizeWord::small);
  CHECK(reply::describe(testing::english(), small_green) == "small green box");
  CHECK(reply::describe(testing::spanish(), small_green) == "caja verde pequeña");
  ObjectDescriptor red_boxes = box("red");
  red_boxes.number = solver::Number::plural;
  CHECK(reply::describe(testing::english(), red_boxes) == "red boxes");
  CHECK(reply::describe(testing::spanish(), red_boxes) == "cajas rojas");
  ObjectDescriptor biggest = box(std::nullopt, solver::SizeWord::big);
  biggest.degree = solver::Degree::superlative;
  CHECK(reply::describe(testing::english(), biggest) == "biggest box");
  CHECK(reply::describe(testing::spanish(), biggest) == "caja más grande");
  ObjectDescriptor near = box();
  auto loc = std::make_shared<solver::LocationDescriptor>();
  loc->relation = solver::Relation::near;
  loc->landmarks.push_back(box("green"));
  near.location = loc;
  CHECK(reply::describe(testing::english(), near) == "box near the green box");
  CHECK(reply::describe(testing::spanish(), near) == "caja cerca de la caja verde");
}

TEST_CASE("unknown descriptions and clarification questions", "[reply]") {
  Phrase unknown = solver::phrase(K::unknown);
  unknown.description = box("green", solver::SizeWord::small);
  CHECK(en(unknown) == "Sorry, I don't know what 'small green box' is.");
  CHECK(es(unknown) == "Lo siento, no sé qué es 'caja verde pequeña'.");
  Phrase which = solver::phrase(K::clarify);
  which.description = box("red");
  which.candidates = {"box3", "box4"};
  CHECK(en(which) == "Which red box do you mean: box3 or box4?");
  CHECK(es(which) == "¿Qué caja roja quieres decir: box3 o box4?");
  Phrase none = solver::phrase(K::none_of_them);
  none.description = box("red", solver::SizeWord::small);
  CHECK(reply::render(testing::spanish(), {none, which}) ==
        "Ninguna de ellas es la caja roja pequeña. ¿Qué caja roja quieres decir: box3 o box4?");
}

TEST_CASE("lists and numbers follow the language's conventions", "[reply]") {
  Phrase which = solver::phrase(K::which);
  which.names = {"box1", "box2", "box3"};
  CHECK(en(which) == "box1, box2 and box3.");
  CHECK(es(which) == "box1, box2 y box3.");
  Phrase at = solver::phrase(K::located);
  at.subject = described(box("green"), "box2");
  at.position = world::Vec2{-3.0, 3.0};
  const Phrase where = with_parts(K::answer, {at});
  CHECK(en(where) == "The green box is at (-3.0, 3.0).");
  CHECK(es(where) == "La caja verde está en (-3,0; 3,0).");
  const Phrase ok = with_parts(
      K::done,
      {with_parts(K::acted, {pushed(described(box("blue"), "box1"), 1.0, solver::Heading::east)})});
  CHECK(en(ok) == "OK, I pushed the blue box 1.0 m east.");
  CHECK(es(ok) == "Vale, empujé la caja azul 1,0 m al este.");
}

TEST_CASE("a conditional: the statement agrees, the pronoun goes before the verb", "[reply]") {
  Phrase red = solver::phrase(K::is_color);
  red.subject = described(box(std::nullopt, solver::SizeWord::small), "box4");
  red.value = "red";
  Phrase so = solver::phrase(K::conditional_done);
  so.because = {red};
  so.parts = {with_parts(K::acted, {pushed(pronoun("box4"), 1.0, solver::Heading::north)})};
  CHECK(en(so) == "The small box is red, so I pushed it 1.0 m north.");
  CHECK(es(so) == "La caja pequeña es roja, así que la empujé 1,0 m al norte.");
  Phrase not_red = solver::phrase(K::is_not_color);
  not_red.subject = pronoun("box1");
  not_red.value = "red";
  not_red.actual = "blue";
  Phrase skipped = solver::phrase(K::step_skipped);
  skipped.because = {not_red};
  Phrase moved = solver::phrase(K::moved_to);
  solver::LocationDescriptor to_box1;
  ObjectDescriptor box1;
  box1.type = "box";
  box1.referent = "box1";
  to_box1.landmarks.push_back(box1);
  moved.place = to_box1;
  const Phrase both =
      with_parts(K::done, {with_parts(K::acted, {with_parts(K::serial, {moved, skipped})})});
  CHECK(en(both) ==
        "OK, I moved to box1, then did nothing more, because it is not red (it is blue).");
  CHECK(es(both) == "Vale, me moví a box1, luego no hice nada más, porque no es roja (es azul).");
}

TEST_CASE("a clause said of another robot is in the third person", "[reply]") {
  Phrase moved = solver::phrase(K::moved_by);
  moved.distance = 1.0;
  moved.heading = solver::Heading::north;
  Phrase r1 = with_parts(K::robot_acted, {moved});
  r1.subject = name("robot1", "robot");
  Phrase r2 = r1;
  r2.subject = name("robot2", "robot");
  const Phrase ok = with_parts(K::done, {r1, r2});
  CHECK(en(ok) == "OK, robot1 moved 1.0 m north and robot2 moved 1.0 m north.");
  CHECK(es(ok) == "Vale, robot1 se movió 1,0 m al norte y robot2 se movió 1,0 m al norte.");
}

TEST_CASE("contractions of the reply file join article and preposition", "[reply]") {
  ObjectDescriptor robot;
  robot.type = "robot";
  robot.givenness = solver::Givenness::definite;
  solver::LocationDescriptor to_robot;
  to_robot.landmarks.push_back(robot);
  Phrase moved = solver::phrase(K::moved_to);
  moved.place = to_robot;
  const Phrase ok = with_parts(K::done, {with_parts(K::acted, {moved})});
  CHECK(en(ok) == "OK, I moved to the robot.");
  CHECK(es(ok) == "Vale, me moví al robot.");
}

TEST_CASE("every outcome kind of the robot or of every task has a wording in both reply files",
          "[reply]") {
  for (std::uint32_t k = 0; k < outcome::kKindCount; ++k) {
    const std::string_view task = outcome::kKinds[k].task;
    INFO(outcome::kKinds[k].name);
    if (task != "" && task != "robot") {
      // Another task's kinds are that task's reply files' to word.
      CHECK(construe::testing::english().wordings[k].empty());
      continue;
    }
    CHECK_FALSE(construe::testing::english().wordings[k].empty());
    CHECK_FALSE(construe::testing::spanish().wordings[k].empty());
  }
}
