// The analyzer's search structures (private to runtime/analyzer). See analyzer.hpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "analyzer/analyzer.hpp"
#include "analyzer/fs.hpp"

namespace construe::analysis {

// Named costs of the search, beyond those of the grammar (which come from the table).
inline constexpr double kImpossible = -1e299;     // at or below: never (log of 0)
inline constexpr double kSkippedWordCost = -30.0;  // a word no root covers in a partial cover

enum class EdgeKind : std::uint8_t { Lexical, Project, Extend, Complete };

// A packed chart item: every analysis of one construction over one span that has filled
// (`filled`) and closed (filled or left out, `closed`) the same constituents. Passive items
// are finished instances; active ones are still open.
struct Item {
  ConstructionIndex cxn = kNone;
  std::uint32_t begin = 0, end = 0;
  bool active = false;
  bool done = false;  // taken off its cell's agenda: its inside score is final
  std::uint8_t last = 0xff;  // the constituent filled last (kept only for strict meets)
  std::uint64_t filled = 0, closed = 0;
  double inside = kImpossible;  // best score of any analysis it packs
  std::uint32_t edges = kNone;  // head of its list of incoming hyperedges
};

// A way to build an item: from a lexical candidate (Lexical), from a finished instance as
// the first filled constituent of a new one (Project), from an open instance and the next
// finished constituent (Extend), or by leaving out an open instance's rest (Complete).
struct Edge {
  EdgeKind kind = EdgeKind::Lexical;
  std::uint32_t head = kNone;
  std::uint32_t tail1 = kNone;  // Lexical: candidate; Project: passive; Extend/Complete: active
  std::uint32_t tail2 = kNone;  // Extend: passive
  std::uint32_t constituent = kNone;  // global constituent index (Project, Extend)
  double weight = 0;
  std::uint32_t next = kNone;  // next edge of the same head
};

struct ItemKey {
  ConstructionIndex cxn;
  std::uint32_t begin, end;
  std::uint64_t filled, closed;
  bool active;
  std::uint8_t last = 0xff;
  friend bool operator==(const ItemKey&, const ItemKey&) = default;
};
struct ItemKeyHash {
  std::size_t operator()(const ItemKey& k) const noexcept;
};

struct Chart {
  std::vector<Item> items;
  std::vector<Edge> edges;
  std::unordered_map<ItemKey, std::uint32_t, ItemKeyHash> index;
  std::vector<LexicalCandidate> candidates;
  std::uint32_t words = 0;
  void clear() {
    items.clear();
    edges.clear();
    index.clear();
    candidates.clear();
  }
};

// Everything a search needs from the caller.
struct SearchContext {
  const Table& table;
  const AnalyzerOptions& options;
  std::chrono::steady_clock::time_point deadline;
  bool timed_out() const { return std::chrono::steady_clock::now() > deadline; }
};

// Builds the chart. `roots_everywhere` lets ROOT start at every word (for a partial cover).
// Returns "" or the reason the search stopped (a limit).
std::string build_chart(const SearchContext& ctx, const Lexicalized& lex, bool roots_everywhere,
                        Chart& chart);

// The passive ROOT item over [begin, end), if the chart has one.
std::uint32_t find_root(const Chart& chart, const Table& t, std::uint32_t begin, std::uint32_t end);

// Analyses drawn best-first from the chart, with their feature structures.
class Deriver {
 public:
  Deriver(const SearchContext& ctx, Chart& chart, AtomPool& atoms);
  // The k-th best analysis of an item that unifies, or nullptr.
  struct Derivation {
    double score;
    GraphRef fs;
    std::uint32_t edge;
    std::uint32_t rank1, rank2;
  };
  const Derivation* get(std::uint32_t item, std::uint32_t k);
  const Arena& arena() const { return arena_; }
  Graph graph(const Derivation& d) const { return arena_.view(d.fs); }
  bool budget_exhausted() const { return budget_exhausted_; }
  std::size_t unifications() const { return unifier_.unifications(); }
  std::size_t failures() const { return unifier_.failures(); }
  // The derivation's full feature structure: rebuilt without the restriction that drops
  // finished constituents, so that every construction's meaning is in it (the SemSpec).
  // Falls back to the restricted structure should a unification fail (it cannot: the
  // restriction only drops what no later unification reaches).
  GraphRef replay(std::uint32_t item, const Derivation& d);
  // The construction tree of a derivation, appended to `tree` (returns its root's index).
  std::uint32_t tree(std::uint32_t item, const Derivation& d, std::vector<ConstructNode>& tree) const;

 private:
  struct Candidate {
    double score;
    std::uint32_t edge, rank1, rank2;
    bool operator<(const Candidate& o) const { return score < o.score; }
  };
  struct Slot {
    bool started = false;
    std::vector<Derivation> list;
    std::vector<Candidate> heap;
    std::unordered_set<std::uint64_t> seen;
  };
  void start(std::uint32_t item);
  void push(Slot& slot, const Edge& e, std::uint32_t e_index, std::uint32_t r1, std::uint32_t r2);
  double estimate(const Edge& e, std::uint32_t r1, std::uint32_t r2);
  bool build(const Edge& e, const Derivation* d1, const Derivation* d2, GraphRef& out);
  bool combine(const Edge& e, const GraphRef* a, const GraphRef* b, bool restrict, GraphRef& out);
  void collect(std::uint32_t item, const Derivation& d, std::vector<ConstructNode>& tree,
               std::uint32_t parent) const;
  std::span<const StringId> drop_for(std::uint32_t constituent);
  std::span<const StringId> drop_all(ConstructionIndex c);

  const SearchContext& ctx_;
  Chart& chart_;
  AtomPool& atoms_;
  Unifier unifier_;
  Arena arena_;
  std::vector<Slot> slots_;
  std::vector<StringId> drop_;
  bool budget_exhausted_ = false;
};

}  // namespace construe::analysis
