// Shared by the analyzer tests (tests/test_analyzer*.cpp): the tables they run on, the
// compRobots sentences of the ICSI reference file, and a printable form of a construction
// tree so that trees of the fast and the reference analyzer compare as strings, and the
// construction list of a best analysis as the ICSI comparisons read it.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/table/table.hpp"

namespace analyzer_test {

// A table file, opened once per process; nullptr when the file is absent.
inline const construe::Table* open_table(const std::string& path) {
  static std::vector<std::pair<std::string, std::unique_ptr<construe::Table>>> cache;
  for (auto& [p, t] : cache) {
    if (p == path) return t.get();
  }
  std::unique_ptr<construe::Table> table;
  if (std::filesystem::exists(path)) {
    auto opened = construe::Table::open(path);
    if (opened) table = std::make_unique<construe::Table>(std::move(opened).value());
  }
  cache.emplace_back(path, std::move(table));
  return cache.back().second.get();
}

// compRobots.prefs compiled by the build (tests/cmake/analyzer.cmake) when ../shared exists.
inline const construe::Table* comp_robots() {
  return open_table(std::string(CONSTRUE_BINARY_DIR) + "/tests/compRobots.ecgt");
}

// The project's own grammars (build/share/<name>.ecgt), when they are built.
inline const construe::Table* own_grammar(const std::string& name) {
  return open_table(std::string(CONSTRUE_BINARY_DIR) + "/share/" + name + ".ecgt");
}

inline std::string icsi_reference_file() {
  return std::string(CONSTRUE_SHARED_DIR) + "/ecg-grammars/reference/compRobots-icsi-analyzer.txt";
}

// Every sentence of the ICSI reference file (its `=== SENTENCE` lines), in order.
inline std::vector<std::string> icsi_sentences() {
  std::vector<std::string> out;
  std::ifstream in(icsi_reference_file());
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("=== ", 0) == 0) out.push_back(line.substr(4));
  }
  return out;
}

// "(ROOT 0 8 rootconstituent:(AddressedImperative 0 8 ...) -end)": construction, span,
// role:child for every child, -name for every constituent left out, and the lexical entry
// of a leaf, so that two trees print the same exactly when they are the same.
inline void tree_text(const construe::Table& t, const std::vector<construe::ConstructNode>& tree,
                      const std::vector<construe::LexicalCandidate>& candidates, std::uint32_t n,
                      std::string& out) {
  const construe::ConstructNode& x = tree[n];
  out += "(" + std::string(t.construction_name(x.construction)) + " " + std::to_string(x.begin) +
         " " + std::to_string(x.end);
  if (x.candidate >= 0) {
    const construe::LexicalCandidate& c = candidates[static_cast<std::size_t>(x.candidate)];
    out += " '" + c.lemma + "/" + c.inflection + "#" + std::to_string(c.entry) + "'";
  }
  for (std::uint32_t c : x.children) {
    out += " " + tree[c].role + ":";
    tree_text(t, tree, candidates, c, out);
  }
  for (const std::string& o : x.omitted)
    out += " -" + o;
  out += ")";
}

inline std::string tree_text(const construe::Table& t, const construe::Analysis& a,
                             const std::vector<construe::LexicalCandidate>& candidates) {
  std::string out;
  for (std::uint32_t r : a.roots) {
    if (!out.empty()) out += " ";
    tree_text(t, a.tree, candidates, r, out);
  }
  return out;
}

// The constructions of the best analysis as "NAME FROM TO" (token spans), sorted: the form
// the ICSI analyzer's "Constructions Used" lists are compared in. Empty without an analysis.
inline std::vector<std::string> best_constructions(const construe::Table& t,
                                                   const construe::AnalysisResult& r) {
  std::vector<std::string> out;
  if (r.analyses.empty()) return out;
  for (const construe::ConstructNode& n : r.analyses.front().tree) {
    out.push_back(std::string(t.construction_name(n.construction)) + " " + std::to_string(n.begin) +
                  " " + std::to_string(n.end));
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string joined(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string out;
  for (const std::string& s : v)
    out += (out.empty() ? "" : sep) + s;
  return out;
}

}  // namespace analyzer_test

#define SKIP_WITHOUT_COMP_ROBOTS()                                                               \
  do {                                                                                           \
    if (!analyzer_test::comp_robots()) {                                                         \
      WARN("skipped: " CONSTRUE_SHARED_DIR "/ecg-grammars is absent (set CONSTRUE_SHARED_DIR)"); \
      return;                                                                                    \
    }                                                                                            \
  } while (0)
