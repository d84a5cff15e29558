// English and Spanish say the same thing the same way: corpus items of corpora/en-robot
// and corpora/es-robot that share a `pair-NAME` tag must give SemSpecs with the same
// schemas and role fillers, turn by turn. The comparison (docs/robot-semantics.md, "The
// parallel comparison") looks only at the graph reached from the root's `m`, drops the
// Spanish discourse role `gender`, and drops empty nodes (no value, nothing informative
// below, and typed exactly as the role that leads to them declares): what remains is
// printed canonically (roles sorted by name, a node reached again printed as a back
// reference) and the two texts must be equal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/table/table.hpp"

namespace fs = std::filesystem;
using construe::AnalysisResult;
using construe::Analyzer;
using construe::SemSpec;
using construe::Table;
namespace corpus = construe::corpus;
namespace format = construe::format;

namespace {

std::string table_path(const std::string& name) {
  return std::string(CONSTRUE_BINARY_DIR) + "/share/" + name + ".ecgt";
}

std::string corpus_path(const std::string& name) {
  return std::string(CONSTRUE_SOURCE_DIR) + "/corpora/" + name;
}

// The canonical text of the meaning graph of one SemSpec.
class Canonical {
 public:
  explicit Canonical(const SemSpec& s) : s_(s), t_(s.table()) {
    for (const format::SchemaRecord& schema : t_.schemas()) {
      auto& roles = declared_[schema.type];
      for (const format::RoleRecord& r : t_.roles(schema))
        roles[std::string(t_.str(r.name))] = r.type;
    }
  }

  std::string of_meaning() {
    auto m = s_.follow(SemSpec::root(), "m");
    if (!m) return "(no meaning)";
    std::string out;
    print(*m, out, 0);
    return out;
  }

 private:
  static constexpr const char* kIgnoredRoles[] = {"gender"};

  static bool ignored(std::string_view role) {
    for (const char* r : kIgnoredRoles) {
      if (role == r) return true;
    }
    return false;
  }

  std::uint32_t declared(std::uint32_t parent, std::string_view role) const {
    auto s = declared_.find(s_.node(parent).type);
    if (s == declared_.end()) return format::kNone;
    auto r = s->second.find(std::string(role));
    return r == s->second.end() ? format::kNone : r->second;
  }

  // Whether the node says anything, reached through a role declared as `declared_type`.
  bool informative(std::uint32_t n, std::uint32_t declared_type) {
    const SemSpec::Node& node = s_.node(n);
    if (node.value) return true;
    if (node.type != format::kNone && node.type != declared_type) return true;
    if (!visiting_.insert(n).second) return false;
    bool any = false;
    for (const auto& [role, child] : node.roles) {
      std::string_view name = s_.role_name(role);
      if (ignored(name)) continue;
      if (informative(child, declared(n, name))) any = true;
    }
    visiting_.erase(n);
    return any;
  }

  void print(std::uint32_t n, std::string& out, int depth) {
    auto seen = ids_.find(n);
    if (seen != ids_.end()) {
      out += "#" + std::to_string(seen->second) + "\n";
      return;
    }
    ids_[n] = static_cast<int>(ids_.size());
    const SemSpec::Node& node = s_.node(n);
    out += std::string(s_.lattice(n)) + ":" + std::string(s_.type_name(n));
    if (node.value) out += " = \"" + *node.value + "\"";
    out += "\n";
    std::vector<std::pair<std::string, std::uint32_t>> roles;
    for (const auto& [role, child] : node.roles)
      roles.emplace_back(std::string(s_.role_name(role)), child);
    std::sort(roles.begin(), roles.end());
    for (const auto& [name, child] : roles) {
      if (ignored(name) || !informative(child, declared(n, name))) continue;
      out += std::string(2 * (depth + 1), ' ') + name + ": ";
      print(child, out, depth + 1);
    }
  }

  const SemSpec& s_;
  const Table& t_;
  std::map<std::uint32_t, std::map<std::string, std::uint32_t>> declared_;
  std::map<std::uint32_t, int> ids_;
  std::set<std::uint32_t> visiting_;
};

}  // namespace

TEST_CASE("English and Spanish pairs give the same meaning", "[grammars][parallel]") {
  auto en_table = Table::open(table_path("en-robot"));
  auto es_table = Table::open(table_path("es-robot"));
  REQUIRE(en_table);
  REQUIRE(es_table);
  auto en_corpus = corpus::read_corpus(corpus_path("en-robot"));
  auto es_corpus = corpus::read_corpus(corpus_path("es-robot"));
  REQUIRE(en_corpus);
  REQUIRE(es_corpus);
  Analyzer en(en_table.value()), es(es_table.value());

  // pair tag -> the items of each language carrying it
  std::map<std::string,
           std::pair<std::vector<const corpus::Item*>, std::vector<const corpus::Item*>>>
      pairs;
  for (const corpus::Item& i : en_corpus.value().items) {
    for (const std::string& t : i.tags) {
      if (t.rfind("pair-", 0) == 0) pairs[t].first.push_back(&i);
    }
  }
  for (const corpus::Item& i : es_corpus.value().items) {
    for (const std::string& t : i.tags) {
      if (t.rfind("pair-", 0) == 0) pairs[t].second.push_back(&i);
    }
  }
  std::size_t compared = 0, seed_pairs = 0;
  std::vector<std::string> failures;
  for (const auto& [tag, sides] : pairs) {
    if (sides.first.empty() || sides.second.empty()) {
      failures.push_back(tag + ": only in " +
                         std::string(sides.first.empty() ? "Spanish" : "English"));
      continue;
    }
    bool seed = false;
    for (const corpus::Item* e : sides.first) {
      for (const corpus::Item* s : sides.second) {
        seed = seed || e->has_tag("seed") || s->has_tag("seed");
        if (e->skip || s->skip) continue;
        if (e->turns.size() != s->turns.size()) {
          failures.push_back(tag + ": " + e->name + " and " + s->name +
                             " have different numbers of turns");
          continue;
        }
        for (std::size_t k = 0; k < e->turns.size(); ++k) {
          AnalysisResult a = en.analyze(e->turns[k].utterance);
          AnalysisResult b = es.analyze(s->turns[k].utterance);
          if (!a.ok || !b.ok || a.analyses.empty() || b.analyses.empty()) {
            failures.push_back(tag + ": '" + e->turns[k].utterance + "' / '" +
                               s->turns[k].utterance + "': not both analysed completely");
            continue;
          }
          std::string ca = Canonical(a.analyses.front().semspec).of_meaning();
          std::string cb = Canonical(b.analyses.front().semspec).of_meaning();
          ++compared;
          if (ca != cb) {
            failures.push_back(tag + ": " + e->file + ":" + std::to_string(e->turns[k].line) +
                               " '" + e->turns[k].utterance + "' and " + s->file + ":" +
                               std::to_string(s->turns[k].line) + " '" + s->turns[k].utterance +
                               "' differ\n--- English\n" + ca + "--- Spanish\n" + cb);
          }
        }
      }
    }
    seed_pairs += seed;
  }
  std::string all;
  for (const std::string& f : failures)
    all += f + "\n";
  INFO(pairs.size() << " pair tags, " << seed_pairs << " with seed items, " << compared
                    << " utterance pairs compared\n"
                    << all);
  CHECK(failures.empty());
  CHECK(seed_pairs >= 9);
  WARN(pairs.size() << " pair tags, " << compared << " utterance pairs compared, "
                    << failures.size() << " failures");
}

TEST_CASE("the canonical meaning ignores form but not content", "[grammars][parallel]") {
  auto en_table = Table::open(table_path("en-robot"));
  auto es_table = Table::open(table_path("es-robot"));
  REQUIRE(en_table);
  REQUIRE(es_table);
  Analyzer en(en_table.value()), es(es_table.value());
  auto meaning = [](Analyzer& a, const char* s) {
    AnalysisResult r = a.analyze(s);
    REQUIRE(r.ok);
    return Canonical(r.analyses.front().semspec).of_meaning();
  };
  // Word order, agreement and gender do not count ...
  CHECK(meaning(es, "es roja la caja?") == meaning(es, "¿es la caja roja?"));
  CHECK(meaning(en, "is the box red?") == meaning(es, "es roja la caja?"));
  CHECK(meaning(en, "push it north") == meaning(es, "la empuja al norte"));
  CHECK(meaning(en, "push it north") == meaning(es, "lo empuja al norte"));
  // The indirect request is the caused-motion command, in both languages.
  CHECK(meaning(en, "I want the red box moved North") == meaning(en, "move the red box North"));
  CHECK(meaning(es, "quiero la caja roja movida al norte") ==
        meaning(es, "mueve la caja roja al norte"));
  // Politeness and punctuation are form.
  CHECK(meaning(en, "Robot1, please push box1 north!") == meaning(en, "Robot1, push box1 north"));
  CHECK(meaning(es, "¡Robot1, empuja box1 al norte!") ==
        meaning(es, "Robot1, por favor empuja box1 al norte."));
  // ... but content does.
  CHECK(meaning(en, "push it north") != meaning(en, "push it south"));
  CHECK(meaning(en, "push the red box north") != meaning(es, "empuja la caja azul al norte"));
  CHECK(meaning(en, "push the red box north") != meaning(es, "empuja las cajas rojas al norte"));
  CHECK(meaning(en, "move to the box") != meaning(en, "move behind the box"));
}
