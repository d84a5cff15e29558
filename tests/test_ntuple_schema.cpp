// Every n-tuple the specializer emits for the project's corpora (the robot's and the card
// game's, in both languages) fits docs/ntuple.schema.json,
// reads into the typed request and is written back the same, and none is not_understood
// where the analysis is complete (the templates cover the grammars' meanings).
#include <catch2/catch.hpp>

#include "construe/analyzer/analyzer.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/request/request.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"
#include "support/json_schema.hpp"

namespace {

// `name` is both the table's (share/NAME.ecgt) and the corpus folder's (corpora/NAME).
void check_corpus(const std::string& name, std::size_t at_least) {
  auto table = construe::Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/" + name + ".ecgt");
  REQUIRE(table);
  auto specializer = construe::Specializer::create(table.value());
  REQUIRE(specializer);
  auto corpus =
      construe::corpus::read_corpus(std::string(CONSTRUE_SOURCE_DIR) + "/corpora/" + name);
  REQUIRE(corpus);
  construe::Analyzer analyzer(table.value());
  std::size_t checked = 0;
  for (const auto& item : corpus.value().items) {
    construe::Discourse discourse(table.value(), specializer.value().task());
    for (const auto& turn : item.turns) {
      auto r = analyzer.analyze(turn.utterance);
      if (!r.ok) continue;
      nlohmann::json n = discourse.resolve(
          specializer.value().specialize(r.analyses.front().semspec, turn.utterance));
      INFO(item.file << ":" << turn.line << ": " << turn.utterance << "\n" << n.dump(2));
      CHECK(construe::testing::validate(construe::testing::ntuple_schema(), n).empty());
      CHECK(n.value("predicate_type", std::string()) != "not_understood");
      // The request it reads into writes the same n-tuple back.
      auto request = construe::request::from_json(n, specializer.value().task().units);
      REQUIRE(request.has_value());
      nlohmann::json written = construe::request::to_json(request.value());
      CHECK(written.at("version") == construe::request::kVersion);
      written.erase("version");
      CHECK(written == n);
      ++checked;
    }
  }
  CHECK(checked >= at_least);
}

}  // namespace

TEST_CASE("the English corpus gives schema-valid n-tuples", "[ntuple][schema]") {
  check_corpus("en-robot", 200);
}
TEST_CASE("the Spanish corpus gives schema-valid n-tuples", "[ntuple][schema]") {
  check_corpus("es-robot", 150);
}
TEST_CASE("the English solitaire corpus gives schema-valid n-tuples", "[ntuple][schema]") {
  check_corpus("en-solitaire", 100);
}
TEST_CASE("the Spanish solitaire corpus gives schema-valid n-tuples", "[ntuple][schema]") {
  check_corpus("es-solitaire", 80);
}

// The card game's templates: a descriptor with no category is a card, and "one" takes its
// antecedent's features (rank, suit, ...) before its colour and place.
TEST_CASE("the solitaire templates give the task's words the engine reads",
          "[ntuple][specializer]") {
  auto table = construe::Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/en-solitaire.ecgt");
  REQUIRE(table);
  auto specializer = construe::Specializer::create(table.value());
  REQUIRE(specializer);
  const construe::TaskWords& words = specializer.value().task();
  CHECK(words.general_type == "card");
  CHECK(words.one_takes == std::vector<std::string>{"features", "color", "location"});
  CHECK(words.units.empty());
}

TEST_CASE("the robot templates give the task's words the engine reads", "[ntuple][specializer]") {
  auto table = construe::Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/en-robot.ecgt");
  REQUIRE(table);
  auto specializer = construe::Specializer::create(table.value());
  REQUIRE(specializer);
  const construe::TaskWords& words = specializer.value().task();
  CHECK(words.general_type == "object");
  CHECK(words.one_takes == std::vector<std::string>{"color", "size", "location", "degree"});
  std::vector<std::pair<std::string, double>> units;
  for (const construe::request::Unit& u : words.units)
    units.emplace_back(u.name, u.metres);
  // The schema's unit names are the robot task's.
  std::vector<std::string> names;
  for (const construe::request::Unit& u : words.units)
    names.push_back(u.name);
  CHECK(construe::testing::ntuple_schema().at(
            "/definitions/distance/properties/units/enum"_json_pointer) == nlohmann::json(names));
  CHECK(units == std::vector<std::pair<std::string, double>>{{"meter", 1.0},
                                                             {"centimeter", 0.01},
                                                             {"square", 1.0},
                                                             {"inch", 0.0254},
                                                             {"foot", 0.3048}});
}
