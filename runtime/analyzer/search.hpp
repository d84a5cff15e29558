// The analyzer's search structures (private to runtime/analyzer). See analyzer.hpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "fs.hpp"

namespace construe::analysis {

// Named costs of the search, beyond those of the grammar (which come from the table).
inline constexpr double kImpossible = -1e299;      // at or below: never (log of 0)
inline constexpr double kSkippedWordCost = -30.0;  // a word no root covers in a partial cover

enum class EdgeKind : std::uint8_t { Lexical, Project, Extend, Complete };

// A packed chart item: every analysis of one construction over one span that has filled
// (`filled`) and closed (filled or left out, `closed`) the same constituents. Passive items
// are finished instances; active ones are still open.
struct Item {
  ConstructionIndex cxn = kNone;
  std::uint32_t begin = 0, end = 0;
  bool active = false;
  bool done = false;         // taken off its cell's agenda: its inside score is final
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

// The chart's items by key: open addressing over item ids, the keys read from the items
// themselves. Clearing is O(1) (a new generation), so that one long sentence does not make
// every later short one pay for its table.
class ItemIndex {
 public:
  std::uint32_t find(const ItemKey& k, const std::vector<Item>& items) const;
  // Records item `id`, whose key is `k` and which is not in the index yet.
  void insert(const ItemKey& k, std::uint32_t id, const std::vector<Item>& items);
  // The item whose key is `k`; when there is none, records `id` (the caller's next item, not
  // in `items` yet) under `k` and returns it. One hash and one probe for both.
  std::uint32_t find_or_insert(const ItemKey& k, std::uint32_t id, const std::vector<Item>& items);
  void clear() {
    if (++generation_ == 0) {  // wrapped around: old entries could look current
      table_.assign(table_.size(), Entry{});
      generation_ = 1;
    }
    count_ = 0;
  }

 private:
  struct Entry {
    std::uint32_t id = kNone, generation = 0;
  };
  void grow(const std::vector<Item>& items);
  std::vector<Entry> table_;
  std::size_t count_ = 0;
  std::uint32_t generation_ = 1;
};

// An open item that can go on past its end, with the constituents it may fill next.
struct OpenItem {
  std::uint32_t id;
  std::uint64_t fillable;
};

// What building a chart needs besides the chart, kept between analyses for its capacity.
struct ChartScratch {
  std::vector<std::vector<std::uint64_t>> predict;    // per position: constructions that may start
  std::vector<std::vector<OpenItem>> actives_ending;  // per position
  std::vector<std::vector<std::uint32_t>> pending;    // per cell: items created in it
  std::vector<std::pair<double, std::uint32_t>> heap;
  std::vector<std::uint32_t> stack;  // for the unary-loop test
  std::vector<std::uint32_t> seen;
};

struct Chart {
  std::vector<Item> items;
  std::vector<Edge> edges;
  ItemIndex index;
  std::vector<LexicalCandidate> candidates;
  std::uint32_t words = 0;
  // The limit that stopped build_chart ("timeout", "max-items", "chart-memory"), or nullptr.
  const char* stopped_by = nullptr;
  ChartScratch scratch;
  void clear() {
    stopped_by = nullptr;
    items.clear();
    edges.clear();
    index.clear();
    candidates.clear();
  }
};

// What every search reads of the grammar, derived from the table once per analyzer instead
// of once per sentence (or per chart item): per construction, which constituents may be left
// out and which roles a finished instance drops; per constituent, the role its filling
// drops; the constructions ROOT lets start a sentence.
class GrammarIndex {
 public:
  explicit GrammarIndex(const Table& t);
  // Bit k: constituent k of construction c is omissible.
  std::uint64_t omissible(ConstructionIndex c) const { return omissible_[c]; }
  // The names of c's constituents not kept in the restriction, sorted.
  std::span<const StringId> drop_all(ConstructionIndex c) const {
    return std::span<const StringId>(drop_roles_)
        .subspan(drop_begin_[c], drop_begin_[c + 1] - drop_begin_[c]);
  }
  // The global constituent's name when its filling drops it from the parent, else nothing.
  std::span<const StringId> drop_for(std::uint32_t constituent) const {
    const StringId& name = constituent_drop_[constituent];
    return name == kNone ? std::span<const StringId>() : std::span<const StringId>(&name, 1);
  }
  // ROOT and the constructions that may start its constituents (empty without a ROOT).
  std::span<const std::uint64_t> root_predict() const { return root_predict_; }

 private:
  std::vector<std::uint64_t> omissible_;
  std::vector<StringId> drop_roles_;
  std::vector<std::uint32_t> drop_begin_;  // per construction and one past the last
  std::vector<StringId> constituent_drop_;
  std::vector<std::uint64_t> root_predict_;
};

// Everything a search needs from the caller.
struct SearchContext {
  const Table& table;
  const AnalyzerOptions& options;
  const GrammarIndex& grammar;
  std::chrono::steady_clock::time_point deadline;
  // Reading the clock costs about as much as a cell of a small chart, so it is read at the
  // first question and then at every kClockStride-th one; once past, the deadline stays past.
  static constexpr std::uint32_t kClockStride = 16;
  mutable std::uint32_t asked = 0;
  mutable bool expired = false;
  bool timed_out() const {
    if (expired) return true;
    if (asked++ % kClockStride != 0) return false;
    expired = std::chrono::steady_clock::now() > deadline;
    return expired;
  }
};

// Builds the chart. `roots_everywhere` lets ROOT start at every word (for a partial cover).
// Returns "" or the reason the search stopped (a limit).
std::string build_chart(const SearchContext& ctx, const Lexicalized& lex, bool roots_everywhere,
                        Chart& chart);

// The passive ROOT item over [begin, end), if the chart has one.
std::uint32_t find_root(const Chart& chart, const Table& t, std::uint32_t begin, std::uint32_t end);

// One chart item's analyses while they are drawn: the ones found (best first) and the
// candidates still queued.
struct DerivationSlot {
  struct Derivation {
    double score;
    GraphRef fs;
    std::uint32_t edge;
    std::uint32_t rank1, rank2;
  };
  struct Candidate {
    double score;
    std::uint32_t edge, rank1, rank2;
    bool operator<(const Candidate& o) const { return score < o.score; }
  };
  bool started = false;
  std::vector<Derivation> list;
  std::vector<Candidate> heap;
  std::vector<GraphRef> full;  // replay's unrestricted structures by rank; node_count 0: not yet
  void clear() {
    started = false;
    list.clear();
    heap.clear();
    full.clear();
  }
};

// A child met while a construction tree is collected: the constituent it fills and its
// derivation (item, rank).
struct TreeChild {
  std::uint32_t constituent, item, rank;
};

// The memory a Deriver works in, kept from one analysis to the next (the Analyzer's
// workspace) so that a sentence does not pay for growing it again.
struct DeriverMemory {
  DeriverMemory(const Table& t, const AtomPool& atoms) : unifier(t, atoms) {}
  Unifier unifier;
  Arena arena;
  std::vector<DerivationSlot> slots;
  std::vector<TreeChild> children;  // the stack of Deriver::tree
};

// Analyses drawn best-first from the chart, with their feature structures.
class Deriver {
 public:
  // Clears `memory` (keeping its capacity) and works in it.
  Deriver(const SearchContext& ctx, Chart& chart, AtomPool& atoms, DeriverMemory& memory);
  using Derivation = DerivationSlot::Derivation;
  // The k-th best analysis of an item that unifies, or nullptr.
  const Derivation* get(std::uint32_t item, std::uint32_t k);
  const Arena& arena() const { return arena_; }
  Graph graph(const Derivation& d) const { return arena_.view(d.fs); }
  bool budget_exhausted() const { return stopped_by_ != nullptr; }
  // "timeout" or "max-unifications" once get() has stopped at a limit, else nullptr.
  const char* stopped_by() const { return stopped_by_; }
  std::size_t unifications() const { return unifier_.unifications() - unifications0_; }
  std::size_t failures() const { return unifier_.failures() - failures0_; }
  // The derivation's full feature structure: rebuilt without the restriction that drops
  // finished constituents, so that every construction's meaning is in it (the SemSpec).
  // Falls back to the restricted structure should a unification fail (it cannot: the
  // restriction only drops what no later unification reaches).
  GraphRef replay(std::uint32_t item, const Derivation& d);
  // The construction tree of a derivation, appended to `tree` (returns its root's index).
  std::uint32_t tree(std::uint32_t item, const Derivation& d,
                     std::vector<ConstructNode>& tree) const;

 private:
  using Slot = DerivationSlot;
  using Candidate = DerivationSlot::Candidate;
  void start(std::uint32_t item);
  void push(Slot& slot, const Edge& e, std::uint32_t e_index, std::uint32_t r1, std::uint32_t r2);
  double estimate(const Edge& e, std::uint32_t r1, std::uint32_t r2);
  bool build(const Edge& e, const Derivation* d1, const Derivation* d2, GraphRef& out);
  bool combine(const Edge& e, const GraphRef* a, const GraphRef* b, bool restrict, GraphRef& out);
  void collect(std::uint32_t item, const Derivation& d, std::vector<ConstructNode>& tree,
               std::uint32_t parent) const;

  const SearchContext& ctx_;
  Chart& chart_;
  AtomPool& atoms_;
  Unifier& unifier_;
  Arena& arena_;
  std::vector<Slot>& slots_;
  std::vector<TreeChild>& children_;
  std::uint64_t unifications0_ = 0, failures0_ = 0;
  const char* stopped_by_ = nullptr;
};

}  // namespace construe::analysis
