// The editor files: the VS Code extension's package.json names a language and a TextMate
// grammar for every ECG file kind, each grammar is valid JSON whose patterns compile, and
// the grammar of .grm files picks out what a reader looks for (definition names, parents,
// ontology types, suppression comments).
#include <catch2/catch.hpp>
#include <regex>
#include <set>

#include "test_lsp_support.hpp"

using namespace lsp_test;

namespace {

const fs::path kExtension = kSource / "editors/vscode";

json read_json(const fs::path& p) {
  return json::parse(slurp(p));
}

// Every match/begin/end pattern of a grammar, by where it sits.
void patterns(const json& j, const std::string& where,
              std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if ((it.key() == "match" || it.key() == "begin" || it.key() == "end") && it->is_string()) {
        out.emplace_back(where + "/" + it.key(), it->get<std::string>());
      } else {
        patterns(*it, where + "/" + it.key(), out);
      }
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      patterns(j[i], where + "/" + std::to_string(i), out);
  }
}

std::smatch search(const std::string& pattern, const std::string& text) {
  static std::string kept;
  kept = text;
  std::smatch m;
  std::regex_search(kept, m, std::regex(pattern));
  return m;
}

}  // namespace

TEST_CASE("editors: every ECG file kind has a language and a grammar", "[lsp][editors]") {
  json package = read_json(kExtension / "package.json");
  std::set<std::string> extensions;
  for (const json& l : package["contributes"]["languages"]) {
    for (const json& e : l["extensions"])
      extensions.insert(e.get<std::string>());
  }
  for (const char* e : {".grm", ".ont", ".tokens", ".prefs", ".ecgmorph", ".morph"})
    CHECK(extensions.count(e) == 1);
  for (const json& g : package["contributes"]["grammars"]) {
    fs::path file = kExtension / g["path"].get<std::string>();
    REQUIRE(fs::exists(file));
    json grammar = read_json(file);
    CHECK(grammar["scopeName"] == g["scopeName"]);
    std::vector<std::pair<std::string, std::string>> all;
    patterns(grammar, file.filename().string(), all);
    CHECK_FALSE(all.empty());
    for (const auto& [where, pattern] : all) {
      INFO(where << ": " << pattern);
      CHECK_NOTHROW(std::regex(pattern));
    }
  }
  CHECK(package["main"] == "./extension.js");
  CHECK(slurp(kExtension / "extension.js").find("args: ['lsp']") != std::string::npos);
}

TEST_CASE("editors: the .grm grammar finds names, parents, ontology types and check ids",
          "[lsp][editors]") {
  json g = read_json(kExtension / "syntaxes/ecg.tmLanguage.json");
  const json& repo = g["repository"];
  std::smatch header = search(repo["header"]["match"], "general construction Kernel");
  REQUIRE(header.size() > 4);
  CHECK(header[1] == "general");
  CHECK(header[3] == "construction");
  CHECK(header[4] == "Kernel");
  CHECK(search(repo["subcase"]["begin"], "  subcase of Kernel, Word").size() > 0);
  std::smatch typed = search(repo["typed"]["match"], "      mod: ColorAdjType");
  CHECK(typed[1] == "mod");
  CHECK(typed[4] == "ColorAdjType");
  CHECK(search(repo["ontology"]["match"], "self.m.category <-- @box")[2] == "box");
  const json& ignore = repo["comments"]["patterns"][0];
  std::smatch ids = search(ignore["match"], "schema A  // ecgc-ignore: unused-construction");
  CHECK(ids[2] == "ecgc-ignore");
  CHECK(ids[3] == " unused-construction");
}
