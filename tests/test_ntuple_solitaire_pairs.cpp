// The card game's English and Spanish grammars share their templates
// (grammars/solitaire/solitaire.templates), so a request has one n-tuple in both
// languages: every pair of tests/data/ntuple/solitaire-pairs.txt ("english | spanish")
// analyses completely in its own table and specializes, each from a fresh discourse, to
// the same n-tuple but for the words said.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"
#include "construe/table/table.hpp"

namespace {

using Pair = std::pair<std::string, std::string>;

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(' ') - first + 1);
}

std::vector<Pair> read_pairs() {
  std::ifstream in(std::string(CONSTRUE_SOURCE_DIR) + "/tests/data/ntuple/solitaire-pairs.txt");
  std::vector<Pair> pairs;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find(" | ");
    REQUIRE(bar != std::string::npos);
    pairs.emplace_back(trimmed(line.substr(0, bar)), trimmed(line.substr(bar + 3)));
  }
  return pairs;
}

construe::Table open_table(const std::string& name) {
  auto table = construe::Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/" + name + ".ecgt");
  REQUIRE(table);
  return std::move(table.value());
}

construe::Specializer create_specializer(const construe::Table& table) {
  auto specializer = construe::Specializer::create(table);
  REQUIRE(specializer);
  return std::move(specializer.value());
}

// One language's table, specializer and analyzer, built in place: the analyzer keeps a
// pointer to the table, so a Language is never moved.
struct Language {
  explicit Language(const std::string& name)
      : table(open_table(name)), specializer(create_specializer(table)), analyzer(table) {}
  Language(const Language&) = delete;
  Language& operator=(const Language&) = delete;

  // The n-tuple of one utterance in a fresh discourse, without the utterance's own words.
  nlohmann::json ntuple(const std::string& utterance) {
    auto r = analyzer.analyze(utterance);
    INFO(utterance);
    REQUIRE(r.ok);
    construe::Discourse discourse(table, specializer.task());
    nlohmann::json n =
        discourse.resolve(specializer.specialize(r.analyses.front().semspec, utterance));
    n.erase("utterance");
    return n;
  }

  construe::Table table;
  construe::Specializer specializer;
  construe::Analyzer analyzer;
};

}  // namespace

TEST_CASE("English and Spanish card-game requests that mean the same give one n-tuple",
          "[ntuple][solitaire]") {
  const std::vector<Pair> pairs = read_pairs();
  REQUIRE(pairs.size() >= 50);
  Language en("en-solitaire");
  Language es("es-solitaire");
  for (const auto& [english, spanish] : pairs) {
    const nlohmann::json a = en.ntuple(english);
    const nlohmann::json b = es.ntuple(spanish);
    INFO(english << "\n  " << a.dump() << "\n" << spanish << "\n  " << b.dump());
    CHECK(a.value("predicate_type", std::string()) != "not_understood");
    CHECK(a == b);
  }
}
