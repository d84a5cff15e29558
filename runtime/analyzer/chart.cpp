// Stage one of the search: the packed chart, built bottom-up over end positions, each span
// best-first, with left-corner prediction deciding which constructions may start where.
#include <algorithm>
#include <bit>

#include "search.hpp"

namespace construe::analysis {

std::size_t ItemKeyHash::operator()(const ItemKey& k) const noexcept {
  std::uint64_t h = k.cxn;
  h = h * 0x9E3779B97F4A7C15ull ^ (std::uint64_t{k.begin} << 32 | k.end);
  h = h * 0x9E3779B97F4A7C15ull ^ k.filled;
  h = h * 0x9E3779B97F4A7C15ull ^
      (k.closed + (k.active ? 0x5bd1e995u : 0u) + (std::uint64_t{k.last} << 56));
  return static_cast<std::size_t>(h ^ (h >> 29));
}

namespace {

bool same_key(const ItemKey& k, const Item& x) {
  return x.cxn == k.cxn && x.begin == k.begin && x.end == k.end && x.filled == k.filled &&
         x.closed == k.closed && x.active == k.active && x.last == k.last;
}

ItemKey key_of(const Item& x) {
  return ItemKey{x.cxn, x.begin, x.end, x.filled, x.closed, x.active, x.last};
}

// What the per-position and per-cell lists of a chart over n words take before any item:
// a list per cell, a prediction bitset (`words` u64) and a list per position.
std::size_t chart_memory_bytes(std::size_t n, std::size_t words) {
  const std::size_t cells = (n + 1) * (n + 1);
  return cells * sizeof(std::vector<std::uint32_t>) +
         (n + 1) * (words * sizeof(std::uint64_t) + 2 * sizeof(std::vector<std::uint32_t>));
}

}  // namespace

std::uint32_t ItemIndex::find(const ItemKey& k, const std::vector<Item>& items) const {
  if (table_.empty()) return kNone;
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = ItemKeyHash{}(k)&mask;; i = (i + 1) & mask) {
    const Entry& e = table_[i];
    if (e.generation != generation_) return kNone;
    if (same_key(k, items[e.id])) return e.id;
  }
}

void ItemIndex::insert(const ItemKey& k, std::uint32_t id, const std::vector<Item>& items) {
  if ((count_ + 1) * 2 > table_.size()) grow(items);
  const std::size_t mask = table_.size() - 1;
  std::size_t i = ItemKeyHash{}(k)&mask;
  while (table_[i].generation == generation_)
    i = (i + 1) & mask;
  table_[i] = Entry{id, generation_};
  ++count_;
}

std::uint32_t ItemIndex::find_or_insert(const ItemKey& k, std::uint32_t id,
                                        const std::vector<Item>& items) {
  if ((count_ + 1) * 2 > table_.size()) grow(items);
  const std::size_t mask = table_.size() - 1;
  std::size_t i = ItemKeyHash{}(k)&mask;
  for (; table_[i].generation == generation_; i = (i + 1) & mask) {
    if (same_key(k, items[table_[i].id])) return table_[i].id;
  }
  table_[i] = Entry{id, generation_};
  ++count_;
  return id;
}

// Doubles the table and puts the current generation's entries back.
void ItemIndex::grow(const std::vector<Item>& items) {
  std::vector<Entry> old;
  old.swap(table_);
  table_.assign(std::max<std::size_t>(64, old.size() * 2), Entry{});
  const std::uint32_t live = generation_;
  generation_ = 1;
  count_ = 0;
  for (const Entry& e : old) {
    if (e.generation == live) insert(key_of(items[e.id]), e.id, items);
  }
}

namespace {

using Bits = std::vector<std::uint64_t>;

bool has(std::span<const std::uint64_t> bits, std::uint32_t i) {
  return i / 64 < bits.size() && ((bits[i / 64] >> (i % 64)) & 1u) != 0;
}
void merge(Bits& into, std::span<const std::uint64_t> from) {
  for (std::size_t w = 0; w < into.size() && w < from.size(); ++w)
    into[w] |= from[w];
}
std::uint64_t low_bits(std::size_t n) {
  return n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
}

class ChartBuilder {
 public:
  ChartBuilder(const SearchContext& ctx, const Lexicalized& lex, bool roots_everywhere,
               Chart& chart)
      : ctx_(ctx),
        t_(ctx.table),
        lex_(lex),
        roots_everywhere_(roots_everywhere),
        chart_(chart),
        predict_(chart.scratch.predict),
        actives_ending_(chart.scratch.actives_ending),
        pending_(chart.scratch.pending),
        heap_(chart.scratch.heap) {}

  std::string run() {
    const auto n = static_cast<std::uint32_t>(lex_.by_start.size());
    chart_.words = n;
    std::size_t lexical = 0;  // the candidates move to the result: room for them at once
    for (const auto& at : lex_.by_start)
      lexical += at.size();
    chart_.candidates.reserve(lexical);
    const std::uint32_t root = t_.parameters().root;
    if (root == kNone || t_.construction(root).nodes_count == 0) {
      return "the grammar has no usable ROOT construction";
    }
    const std::size_t words = t_.construction_words();
    const std::span<const std::uint64_t> root_predict = ctx_.grammar.root_predict();
    // The chart's per-cell lists are (n + 1)^2: refused before they are allocated when they
    // would not fit the memory bound.
    const std::size_t need = chart_memory_bytes(n, words);
    if (need > kMaxChartBytes) {
      chart_.stopped_by = "chart-memory";
      return "the chart for " + std::to_string(n) + " words would need " +
             std::to_string(need >> 20) + " MiB; the limit is " +
             std::to_string(kMaxChartBytes >> 20) + " MiB";
    }
    // The per-position and per-cell lists keep their capacity from earlier analyses.
    predict_.resize(std::max<std::size_t>(predict_.size(), n + 1));
    for (std::uint32_t i = 0; i <= n; ++i) {
      predict_[i].assign(words, 0);
      if (i == 0 || roots_everywhere_) merge(predict_[i], root_predict);
    }
    actives_ending_.resize(std::max<std::size_t>(actives_ending_.size(), n + 1));
    for (std::uint32_t i = 0; i <= n; ++i)
      actives_ending_[i].clear();
    const std::size_t cells = std::size_t{n + 1} * (n + 1);
    pending_.resize(std::max(pending_.size(), cells));
    for (std::size_t c = 0; c < cells; ++c)
      pending_[c].clear();
    for (std::uint32_t j = 1; j <= n; ++j) {
      add_lexical_items(j);
      for (std::uint32_t i = j; i-- > 0;) {
        process_cell(i, j);
        if (chart_.items.size() > ctx_.options.max_items) {
          chart_.stopped_by = "max-items";
          return "the analysis needs more than " + std::to_string(ctx_.options.max_items) +
                 " chart items (--max-items)";
        }
        if (ctx_.timed_out()) {
          chart_.stopped_by = "timeout";
          return "the analysis took longer than " + std::to_string(ctx_.options.timeout_ms) +
                 " ms (--timeout)";
        }
      }
      for (const OpenItem& a : actives_ending_[j])
        predict_from(a, predict_[j]);
    }
    return "";
  }

 private:
  std::size_t cell(std::uint32_t i, std::uint32_t j) const {
    return std::size_t{i} * (chart_.words + 1) + j;
  }

  std::uint64_t omissible(ConstructionIndex c) const { return ctx_.grammar.omissible(c); }

  double omission_cost(const format::ConstructionRecord& c, std::uint64_t set) const {
    double cost = 0;
    auto ks = t_.constituents(c);
    for (std::uint64_t s = set; s != 0; s &= s - 1)
      cost += ks[static_cast<std::size_t>(std::countr_zero(s))].omit_cost;
    return cost;
  }

  // Open constituents that may be filled next: their unfilled predecessors can be left out.
  std::uint64_t fillable_next(const Item& a) const {
    const format::ConstructionRecord& c = t_.construction(a.cxn);
    auto ks = t_.constituents(c);
    std::uint64_t open = ~a.closed & low_bits(ks.size()), out = 0, omit = omissible(a.cxn);
    for (std::uint64_t s = open; s != 0; s &= s - 1) {
      auto r = static_cast<std::size_t>(std::countr_zero(s));
      if ((ks[r].predecessors & ~a.closed & ~omit) == 0) out |= std::uint64_t{1} << r;
    }
    return out;
  }

  void predict_from(const OpenItem& a, Bits& into) const {
    const Item& item = chart_.items[a.id];
    auto ks = t_.constituents(t_.construction(item.cxn));
    for (std::uint64_t s = a.fillable; s != 0; s &= s - 1) {
      merge(into, t_.predictions(ks[static_cast<std::size_t>(std::countr_zero(s))]));
    }
  }

  void add_lexical_items(std::uint32_t j) {
    for (std::uint32_t start = j >= 2 ? j - 2 : 0; start < j; ++start) {
      for (const LexicalCandidate& c : lex_.by_start[start]) {
        if (c.end != j || !has(predict_[start], c.construction)) continue;
        chart_.candidates.push_back(c);
        auto cand = static_cast<std::uint32_t>(chart_.candidates.size() - 1);
        add_edge(ItemKey{c.construction, start, j, 0, 0, false},
                 Edge{EdgeKind::Lexical, kNone, cand, kNone, kNone, 0.0, kNone}, 0.0);
      }
    }
  }

  // Whether `target` is among the items `from` is built from within its own span (a unary
  // chain); an edge closing such a loop would make analyses infinitely many.
  bool reaches(std::uint32_t from, std::uint32_t target) {
    std::vector<std::uint32_t>& stack = chart_.scratch.stack;
    std::vector<std::uint32_t>& seen = chart_.scratch.seen;  // a unary chain: a few items
    stack.assign(1, from);
    seen.clear();
    while (!stack.empty()) {
      std::uint32_t x = stack.back();
      stack.pop_back();
      if (x == target) return true;
      if (std::find(seen.begin(), seen.end(), x) != seen.end()) continue;
      seen.push_back(x);
      const Item& ix = chart_.items[x];
      for (std::uint32_t e = ix.edges; e != kNone; e = chart_.edges[e].next) {
        const Edge& edge = chart_.edges[e];
        if (edge.kind != EdgeKind::Project && edge.kind != EdgeKind::Complete) continue;
        const Item& tail = chart_.items[edge.tail1];
        if (tail.begin == ix.begin && tail.end == ix.end) stack.push_back(edge.tail1);
      }
    }
    return false;
  }

  void add_edge(const ItemKey& key, Edge edge, double score) {
    const auto next_id = static_cast<std::uint32_t>(chart_.items.size());
    const std::uint32_t id = chart_.index.find_or_insert(key, next_id, chart_.items);
    if (id == next_id) {
      Item item;
      item.cxn = key.cxn;
      item.begin = key.begin;
      item.end = key.end;
      item.active = key.active;
      item.filled = key.filled;
      item.closed = key.closed;
      item.last = key.last;
      chart_.items.push_back(item);
      pending_[cell(key.begin, key.end)].push_back(id);
    } else if (chart_.items[id].done) {
      bool same_cell_tail = edge.kind == EdgeKind::Project || edge.kind == EdgeKind::Complete;
      if (same_cell_tail && reaches(edge.tail1, id)) return;
    }
    Item& item = chart_.items[id];
    edge.head = id;
    edge.next = item.edges;
    chart_.edges.push_back(edge);
    item.edges = static_cast<std::uint32_t>(chart_.edges.size() - 1);
    if (score > item.inside && !item.done) {
      item.inside = score;
      if (key.begin == cur_begin_ && key.end == cur_end_) {
        heap_.emplace_back(score, id);
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
  }

  void process_cell(std::uint32_t i, std::uint32_t j) {
    cur_begin_ = i;
    cur_end_ = j;
    heap_.clear();
    for (std::uint32_t id : pending_[cell(i, j)])
      heap_.emplace_back(chart_.items[id].inside, id);
    std::make_heap(heap_.begin(), heap_.end());
    std::size_t passives = 0, actives = 0;
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end());
      auto [score, id] = heap_.back();
      heap_.pop_back();
      Item& item = chart_.items[id];
      if (item.done || score < item.inside) continue;
      if (item.active ? ++actives > ctx_.options.max_cell_actives
                      : ++passives > ctx_.options.max_cell_passives) {
        continue;  // the beam: worse than the ones kept
      }
      item.done = true;
      if (item.active) {
        process_active(id);
      } else {
        process_passive(id);
      }
    }
    cur_begin_ = cur_end_ = kNone;
  }

  void process_active(std::uint32_t a) {
    const Item item = chart_.items[a];
    const format::ConstructionRecord& c = t_.construction(item.cxn);
    std::uint64_t open = ~item.closed & low_bits(c.constituents_count);
    if ((open & ~omissible(item.cxn)) == 0) {
      double w = omission_cost(c, open);
      add_edge(ItemKey{item.cxn, item.begin, item.end, 0, 0, false},
               Edge{EdgeKind::Complete, kNone, a, kNone, kNone, w, kNone}, item.inside + w);
    }
    if (item.end < chart_.words) {
      const std::uint64_t next = fillable_next(item);
      if (next != 0) actives_ending_[item.end].push_back(OpenItem{a, next});
    }
  }

  void process_passive(std::uint32_t p) {
    const Item item = chart_.items[p];
    extend_actives(p, item);
    project(p, item);
  }

  void extend_actives(std::uint32_t p, const Item& child) {
    const std::vector<OpenItem>& actives = actives_ending_[child.begin];
    for (std::size_t x = 0; x < actives.size(); ++x) {
      const OpenItem open = actives[x];
      const Item a = chart_.items[open.id];
      const format::ConstructionRecord& c = t_.construction(a.cxn);
      auto ks = t_.constituents(c);
      const std::uint64_t omit = omissible(a.cxn);
      for (std::uint64_t s = open.fillable; s != 0; s &= s - 1) {
        auto r = static_cast<std::uint32_t>(std::countr_zero(s));
        const format::ConstituentRecord& k = ks[r];
        if (!has(t_.fillers(k), child.cxn)) continue;
        std::uint64_t omitted = k.predecessors & ~a.closed;
        if ((omitted & ~omit) != 0) continue;
        if (ctx_.options.strict_meets && !meets_allows(a, k)) continue;
        double w = omission_cost(c, omitted) + k.local_cost + k.expansion_cost;
        std::uint64_t bit = std::uint64_t{1} << r;
        std::uint8_t last = ctx_.options.strict_meets ? static_cast<std::uint8_t>(r) : 0xff;
        add_edge(ItemKey{a.cxn, a.begin, child.end, a.filled | bit, a.closed | omitted | bit, true,
                         last},
                 Edge{EdgeKind::Extend, kNone, open.id, p, c.constituents_begin + r, w, kNone},
                 a.inside + child.inside + w);
      }
    }
  }

  // The strict reading of `a meets b`: when a is filled, b may only be filled right after
  // it, so nothing else was filled in between.
  bool meets_allows(const Item& a, const format::ConstituentRecord& k) const {
    std::uint64_t m = k.meets_before & a.filled;
    if (m == 0) return true;
    return a.last != 0xff && ((m >> a.last) & 1u) != 0;
  }

  void project(std::uint32_t p, const Item& child) {
    const format::ConstructionRecord& cc = t_.construction(child.cxn);
    for (std::uint32_t q : t_.projections(cc)) {
      const format::ConstituentRecord& k = t_.all_constituents()[q];
      if (!has(predict_[child.begin], k.construction)) continue;
      const format::ConstructionRecord& owner = t_.construction(k.construction);
      if (owner.nodes_count == 0) continue;
      if ((k.predecessors & ~omissible(k.construction)) != 0) continue;
      double w = omission_cost(owner, k.predecessors) + k.local_cost + k.expansion_cost;
      const std::uint32_t r = q - owner.constituents_begin;
      std::uint64_t bit = std::uint64_t{1} << r;
      std::uint8_t last = ctx_.options.strict_meets ? static_cast<std::uint8_t>(r) : 0xff;
      add_edge(
          ItemKey{k.construction, child.begin, child.end, bit, k.predecessors | bit, true, last},
          Edge{EdgeKind::Project, kNone, p, kNone, q, w, kNone}, child.inside + w);
    }
  }

  const SearchContext& ctx_;
  const Table& t_;
  const Lexicalized& lex_;
  bool roots_everywhere_;
  Chart& chart_;
  std::vector<Bits>& predict_;
  std::vector<std::vector<OpenItem>>& actives_ending_;
  std::vector<std::vector<std::uint32_t>>& pending_;
  std::vector<std::pair<double, std::uint32_t>>& heap_;
  std::uint32_t cur_begin_ = kNone, cur_end_ = kNone;
};

}  // namespace

std::string build_chart(const SearchContext& ctx, const Lexicalized& lex, bool roots_everywhere,
                        Chart& chart) {
  return ChartBuilder(ctx, lex, roots_everywhere, chart).run();
}

std::uint32_t find_root(const Chart& chart, const Table& t, std::uint32_t begin,
                        std::uint32_t end) {
  return chart.index.find(ItemKey{t.parameters().root, begin, end, 0, 0, false}, chart.items);
}

}  // namespace construe::analysis
