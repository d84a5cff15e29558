// The discourse on the typed request: the specializer's n-tuple read with its internal
// fields (gender, accepted type), pronouns agreeing in gender through the Spanish grammar,
// "one" keeping a new colour, a pronoun with no antecedent, and a group where one object
// is meant.
#include <catch2/catch.hpp>
#include <map>
#include <memory>

#include "construe/analyzer/analyzer.hpp"
#include "construe/specializer/discourse.hpp"

using construe::Discourse;
using construe::request::Givenness;
using construe::request::ObjectDescriptor;
using construe::request::PredicateType;
using construe::request::Process;
using construe::request::ProcessKind;
using construe::request::Request;
using construe::request::SizeWord;

namespace {

// A robot grammar built with the project (build/share), with its analyzer and specializer
// (both refer to the table, which therefore stays where it is).
struct Grammar {
  explicit Grammar(construe::Table t)
      : table(std::move(t)),
        analyzer(table),
        specializer(construe::Specializer::create(table).value()) {}
  construe::Table table;
  construe::Analyzer analyzer;
  construe::Specializer specializer;
};

Grammar& grammar(const std::string& lang) {
  static std::map<std::string, std::unique_ptr<Grammar>> cache;
  auto& g = cache[lang];
  if (!g) {
    auto t =
        construe::Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/" + lang + "-robot.ecgt");
    REQUIRE(t);
    REQUIRE(construe::Specializer::create(t.value()));
    g = std::make_unique<Grammar>(std::move(t).value());
  }
  return *g;
}

// One sentence through the analyzer, the specializer and the discourse.
construe::Resolved say(Grammar& g, Discourse& d, const std::string& sentence) {
  auto a = g.analyzer.analyze(sentence);
  INFO(sentence);
  REQUIRE(a.ok);
  REQUIRE_FALSE(a.analyses.empty());
  return d.read(g.specializer.specialize(a.analyses.front().semspec, sentence));
}

ObjectDescriptor box(const char* color, std::optional<SizeWord> size = std::nullopt) {
  ObjectDescriptor d;
  d.type = "box";
  d.givenness = Givenness::definite;
  d.stated.givenness = true;
  d.color = color;
  d.size = size;
  return d;
}

ObjectDescriptor pronoun() {
  ObjectDescriptor d;
  d.pronoun = "personal";
  d.stated.number = true;
  return d;
}

Request push(ObjectDescriptor object) {
  Request r;
  r.type = PredicateType::command;
  Process p;
  p.kind = ProcessKind::caused_motion;
  p.action = "push";
  p.acted_upon.push_back(std::move(object));
  r.process = std::move(p);
  return r;
}

const ObjectDescriptor& pushed(const Request& r) {
  REQUIRE(r.process);
  REQUIRE(r.process->acted_upon.size() == 1);
  return r.process->acted_upon.front();
}

}  // namespace

TEST_CASE("a Spanish pronoun resolves to the nearest antecedent of its gender", "[discourse]") {
  Grammar& es = grammar("es");
  Discourse d(es.table, es.specializer.task());
  say(es, d, "¿dónde está la caja azul?");
  say(es, d, "¿dónde está el bloque rojo?");
  // "ella" is feminine: the blue box (caja), not the red block (bloque) mentioned since.
  construe::Resolved her = say(es, d, "Robot1, muévete a ella!");
  REQUIRE(her.request);
  const ObjectDescriptor& goal = her.request.value().process->goal->landmarks.at(0);
  CHECK(goal.type == "box");
  CHECK(goal.color == "blue");
  CHECK(goal.pronoun);
  CHECK(goal.gender);  // the internal field is read into the request ...
  CHECK(goal.pointer == "/process/goal/object");
  CHECK_FALSE(her.ntuple["process"]["goal"]["object"].contains("_gender"));  // ... not written
  construe::Resolved him = say(es, d, "Robot1, muévete a él!");
  REQUIRE(him.request);
  CHECK(him.request.value().process->goal->landmarks.at(0).type == "block");
  CHECK(him.ntuple["process"]["goal"]["object"]["color"] == "red");
}

TEST_CASE("a pronoun agrees in gender where the language marks it", "[discourse]") {
  Grammar& es = grammar("es");
  Discourse d(es.table, es.specializer.task());
  ObjectDescriptor feminine = box("blue");
  feminine.gender = "feminine";
  ObjectDescriptor masculine = box("red");
  masculine.type = "block";
  masculine.gender = "masculine";
  Request first = push(feminine), second = push(masculine);
  CHECK_FALSE(d.resolve(first));
  CHECK_FALSE(d.resolve(second));
  ObjectDescriptor her = pronoun();
  her.gender = "feminine";
  Request r = push(her);
  CHECK_FALSE(d.resolve(r));
  CHECK(pushed(r).type == "box");
  CHECK(pushed(r).color == "blue");
  // Without a gender (a language that marks none) the nearest description agrees, not the
  // pronoun just resolved: a pronoun's own resolution serves only when none is left.
  Request it = push(pronoun());
  CHECK_FALSE(d.resolve(it));
  CHECK(pushed(it).type == "block");
  REQUIRE(d.referents().size() == 4);
  CHECK(d.referents()[2].descriptor.gender == "feminine");  // "her", resolved
  CHECK(d.referents()[3].descriptor.gender == "masculine");
}

TEST_CASE("'one' with a new colour keeps it and takes the category", "[discourse]") {
  Grammar& en = grammar("en");
  Discourse d(en.table, en.specializer.task());
  Request small_red = push(box("red", SizeWord::small));
  CHECK_FALSE(d.resolve(small_red));
  ObjectDescriptor one;
  one.type = en.specializer.task().general_type;
  one.anaphoric_one = true;
  one.color = "blue";
  Request blind = push(one);
  CHECK_FALSE(d.resolve(blind));  // no world: every qualifier it lacks
  CHECK(pushed(blind).type == "box");
  CHECK(pushed(blind).color == "blue");
  CHECK(pushed(blind).size == SizeWord::small);

  // With a world of one blue box, the category alone makes "the blue one" unique.
  const construe::ReferenceQuery world = [](const ObjectDescriptor& q) {
    std::vector<std::string> out;
    if (q.type == "box" && (!q.color || *q.color == "blue") && q.size != SizeWord::small)
      out.emplace_back("box1");
    if (q.type == "box" && (!q.color || *q.color == "red")) out.emplace_back("box2");
    return out;
  };
  Discourse seeing(en.table, en.specializer.task());
  CHECK_FALSE(seeing.resolve(small_red));
  Request seen = push(one);
  CHECK_FALSE(seeing.resolve(seen, &world));
  CHECK(pushed(seen).type == "box");
  CHECK(pushed(seen).color == "blue");
  CHECK_FALSE(pushed(seen).size);

  // Through the grammar: "the blue one" after "push the small red box".
  Discourse said(en.table, en.specializer.task());
  say(en, said, "push the small red box");
  construe::Resolved r = say(en, said, "push the blue one");
  REQUIRE(r.request);
  CHECK(pushed(r.request.value()).type == "box");
  CHECK(r.ntuple["process"]["acted_upon"]["color"] == "blue");
  CHECK(r.ntuple["process"]["acted_upon"]["size"] == "small");
}

TEST_CASE("a pronoun with no antecedent is of the task's general type", "[discourse]") {
  Grammar& en = grammar("en");
  Discourse d(en.table, en.specializer.task());
  Request r = push(pronoun());
  CHECK_FALSE(d.resolve(r));
  CHECK(pushed(r).type == en.specializer.task().general_type);
  CHECK(pushed(r).pronoun);
  CHECK(pushed(r).pointer == "/process/acted_upon");
  construe::Resolved said = say(en, d, "push it");
  REQUIRE(said.request);
  CHECK(said.ntuple["process"]["acted_upon"]["type"] == "object");

  // A task without a general type cannot make it a request: the fault names the place.
  const construe::TaskWords no_general{"", {"color"}, {}};
  Discourse bare(en.table, no_general);
  Request unnamed = push(pronoun());
  auto fault = bare.resolve(unnamed);
  REQUIRE(fault);
  CHECK(fault->pointer == "/process/acted_upon/type");
}

TEST_CASE("'them' for a group where one object is meant is refused at its place", "[discourse]") {
  Grammar& en = grammar("en");
  Discourse d(en.table, en.specializer.task());
  say(en, d, "push box1 and box2 north");
  construe::Resolved them = say(en, d, "push them");
  REQUIRE(them.request);
  CHECK(them.request.value().process->acted_upon_group);
  CHECK(them.request.value().process->acted_upon.size() == 2);
  CHECK(them.request.value().process->acted_upon.at(1).pointer == "/process/acted_upon/1");
  ObjectDescriptor plural = pronoun();
  plural.number = construe::request::Number::plural;
  Request where;
  where.type = PredicateType::query;
  where.return_type = construe::request::ReturnType::location;
  where.query.emplace();
  where.query->predication.protagonist = plural;
  auto fault = d.resolve(where);
  REQUIRE(fault);
  CHECK(fault->pointer == "/query/predication/protagonist");
}

TEST_CASE("'one' with a feature of its own takes the antecedent's other features", "[discourse]") {
  Grammar& en = grammar("en");
  construe::TaskWords cards = en.specializer.task();
  cards.one_takes = {"features", "color"};
  Discourse d(en.table, cards);
  ObjectDescriptor five;
  five.type = "card";
  five.givenness = Givenness::definite;
  five.stated.givenness = true;
  five.color = "red";
  five.features = {{"rank", "five"}};
  Request red_five = push(five);
  CHECK_FALSE(d.resolve(red_five));
  // "the hearts one": the rank comes from "the red five", the suit is its own.
  ObjectDescriptor one;
  one.type = cards.general_type;
  one.anaphoric_one = true;
  one.features = {{"suit", "hearts"}};
  Request hearts = push(one);
  CHECK_FALSE(d.resolve(hearts));
  CHECK(pushed(hearts).type == "card");
  CHECK(pushed(hearts).features ==
        std::map<std::string, std::string>{{"rank", "five"}, {"suit", "hearts"}});
  CHECK(pushed(hearts).color == "red");
}
