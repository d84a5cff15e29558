// The seed paper's requests, in English and Spanish, against golden n-tuples (files in
// tests/golden/ntuple): each language gives the golden n-tuple, so the two are equal, and
// every n-tuple fits docs/ntuple.schema.json.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "construe/analyzer/analyzer.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"
#include "support/json_schema.hpp"

using nlohmann::json;

namespace {

struct Language {
  std::optional<construe::Table> table;
  std::optional<construe::Analyzer> analyzer;
  std::optional<construe::Specializer> specializer;
};

Language& language(const std::string& lang) {
  static std::map<std::string, Language> cache;
  Language& l = cache[lang];
  if (!l.table) {
    auto t =
        construe::Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/" + lang + "-robot.ecgt");
    REQUIRE(t);
    l.table = std::move(t).value();
    l.analyzer.emplace(*l.table);
    auto s = construe::Specializer::create(*l.table);
    REQUIRE(s);
    l.specializer = std::move(s).value();
  }
  return l;
}

json ntuple(const std::string& lang, const std::string& sentence) {
  Language& l = language(lang);
  auto r = l.analyzer->analyze(sentence);
  INFO(lang << ": " << sentence);
  REQUIRE(r.ok);
  construe::Discourse discourse(*l.table, l.specializer->task());
  json n = discourse.resolve(l.specializer->specialize(r.analyses.front().semspec, sentence));
  n.erase("utterance");
  return n;
}

struct Seed {
  std::string name, english, spanish;
};

std::vector<Seed> seeds() {
  std::ifstream in(std::string(CONSTRUE_SOURCE_DIR) + "/tests/golden/ntuple/seeds.tsv");
  std::vector<Seed> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Seed s;
    std::getline(fields, s.name, '\t');
    std::getline(fields, s.english, '\t');
    std::getline(fields, s.spanish, '\t');
    out.push_back(s);
  }
  return out;
}

json golden(const std::string& name) {
  std::ifstream in(std::string(CONSTRUE_SOURCE_DIR) + "/tests/golden/ntuple/" + name + ".json");
  REQUIRE(in);
  return json::parse(in);
}

}  // namespace

TEST_CASE("every seed request gives its golden n-tuple in English and in Spanish",
          "[ntuple][golden]") {
  std::vector<Seed> all = seeds();
  REQUIRE(all.size() >= 10);
  for (const Seed& s : all) {
    json expected = golden(s.name);
    json en = ntuple("en", s.english);
    INFO(s.name << " (English): " << s.english);
    CHECK(en == expected);
    CHECK(construe::testing::validate(construe::testing::ntuple_schema(), en).empty());
    if (s.spanish.empty()) continue;
    json es = ntuple("es", s.spanish);
    INFO(s.name << " (Spanish): " << s.spanish);
    CHECK(es == expected);
    CHECK(es == en);
  }
}
