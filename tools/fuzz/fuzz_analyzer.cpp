// libFuzzer target for the analyzer: the input is an utterance (any bytes: invalid UTF-8,
// control characters, very long words, many words). The table is built once at start-up
// from a seed grammar through the whole compiler (the tiny grammar of tests/data/table, or
// the prefs file named by $CONSTRUE_FUZZ_PREFS, e.g. grammars/en-robot/en-robot.prefs).
// Each input gets a fresh Analyzer so that a crash reproduces from its input alone; the
// results are read to the end (trees, candidates, SemSpecs as JSON). docs/fuzzing.md.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "construe/analyzer/analyzer.hpp"
#include "construe/table/table.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"

namespace {

construe::Table build_seed_table() {
  const char* env = std::getenv("CONSTRUE_FUZZ_PREFS");
  const std::string prefs = env && *env ? env : CONSTRUE_FUZZ_SEED_PREFS;
  ecgc::Diagnostics diags;
  std::optional<ecgc::Project> project = ecgc::load_project(prefs, diags);
  if (!project) {
    std::fprintf(stderr, "fuzz_analyzer: cannot read %s\n", prefs.c_str());
    std::abort();
  }
  ecgc::Grammar grammar = ecgc::resolve(*project, diags);
  ecgc::TableSummary summary;
  std::vector<std::byte> bytes;
  if (!diags.has_errors()) bytes = ecgc::build_table(grammar, *project, diags, summary);
  if (diags.has_errors()) {
    std::fprintf(stderr, "fuzz_analyzer: %s has %zu error(s)\n", prefs.c_str(),
                 diags.error_count());
    std::abort();
  }
  auto table = construe::Table::from_bytes(std::move(bytes));
  if (!table) {
    std::fprintf(stderr, "fuzz_analyzer: %s\n", table.error().message.c_str());
    std::abort();
  }
  std::fprintf(stderr, "fuzz_analyzer: seed table from %s, %zu constructions\n", prefs.c_str(),
               table.value().constructions().size());
  return std::move(table).value();
}

const construe::Table& seed_table() {
  static const construe::Table table = build_seed_table();
  return table;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  seed_table();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  construe::Analyzer analyzer(seed_table());
  std::string_view utterance(reinterpret_cast<const char*>(data), size);
  construe::AnalysisResult r = analyzer.analyze(utterance);
  std::size_t digest = r.tokens.size() + r.candidates.size() + r.error.size();
  for (const construe::Analysis& a : r.analyses) {
    for (const construe::ConstructNode& n : a.tree) {
      digest += n.children.size() + n.omitted.size() + n.role.size() + (n.end - n.begin);
      if (n.construction != construe::format::kNone)
        digest += seed_table().construction_name(n.construction).size();
    }
    digest += a.semspec.to_json().dump().size();
  }
  for (const std::string& m : construe::unknown_word_messages(r))
    digest += m.size();
  return digest == 0xdeadbeef ? 1 : 0;  // never true; keeps the reads
}
