// The reference analyzer (reference.hpp): every analysis of every span, unified eagerly.
// Written apart from chart.cpp and derive.cpp on purpose; it shares only the table, the
// lexicon and the unification primitive with them.
#include "construe/analyzer/reference.hpp"

#include <algorithm>
#include <bit>

#include "fs.hpp"
#include "search.hpp"  // the named costs kSkippedWordCost and kImpossible only

namespace construe {
namespace {

using analysis::Graph;
using analysis::GraphRef;
using analysis::kNone;

// A complete instance over a span: a lexical item, or a partial instance whose open
// constituents are all left out.
struct Complete {
  ConstructionIndex cxn;
  std::uint32_t begin, end;
  double cost;
  GraphRef fs;
  std::uint32_t from;  // the partial instance it closes, or (lexical) the candidate
  bool lexical;
};

// A partial instance: some constituents filled, left to right, the rest open or left out.
struct Partial {
  ConstructionIndex cxn;
  std::uint32_t begin, end;
  std::uint64_t filled, closed;  // closed: filled or left out
  std::uint8_t last;             // the constituent filled last
  double cost;
  GraphRef fs;
  std::uint32_t prev;   // the partial instance this one extends; kNone for the first fill
  std::uint32_t child;  // the complete instance filling `last`
};

std::uint64_t low_bits(std::size_t n) {
  return n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
}

bool usable(const format::ConstructionRecord& c) {
  return c.nodes_count > 0 && (c.flags & (format::kGeneral | format::kMorph)) == 0;
}

SemSpec to_semspec(const Table& t, const Graph& g, const analysis::AtomPool& atoms) {
  std::vector<SemSpec::Node> nodes(g.node_count);
  for (std::uint32_t i = 0; i < g.node_count; ++i) {
    nodes[i].type = g.nodes[i].type;
    nodes[i].flags = static_cast<std::uint16_t>(g.nodes[i].flags);
    if (g.nodes[i].atom != kNone) nodes[i].value = std::string(atoms.str(g.nodes[i].atom));
    for (const analysis::Arc& a : analysis::arcs_of(g, i))
      nodes[i].roles.emplace_back(a.role, a.target);
  }
  return SemSpec(t, std::move(nodes));
}

class Reference {
 public:
  Reference(const Table& t, const ReferenceOptions& o, std::uint32_t words, double penalty)
      : penalty_(penalty), t_(t), o_(o), n_(words), atoms_(t), unifier_(t, atoms_) {
    complete_at_.resize(std::size_t{n_ + 1} * (n_ + 1));
    partial_at_.resize(complete_at_.size());
    firsts_.resize(t.constructions().size());
    firsts_known_.assign(t.constructions().size(), false);
  }

  void run(const Lexicalized& lex, ReferenceResult& out) {
    for (const auto& at : lex.by_start)
      out.candidates.insert(out.candidates.end(), at.begin(), at.end());
    for (std::uint32_t j = 1; j <= n_ && !over_; ++j) {
      for (std::uint32_t i = j; i-- > 0 && !over_;)
        fill_cell(i, j, out.candidates);
    }
    out.instances = completes_.size() + partials_.size();
    if (over_) {
      out.error = "the reference analyzer stopped at " + std::to_string(o_.max_instances) +
                  " instances (too ambiguous for exhaustive search)";
      return;
    }
    collect_complete(out);
    if (out.costs.empty()) collect_partial(out);
  }

 private:
  std::size_t cell(std::uint32_t i, std::uint32_t j) const { return std::size_t{i} * (n_ + 1) + j; }

  void fill_cell(std::uint32_t i, std::uint32_t j, const std::vector<LexicalCandidate>& cands) {
    for (std::size_t c = 0; c < cands.size(); ++c) {
      if (cands[c].begin == i && cands[c].end == j)
        add_lexical(cands[c], static_cast<std::uint32_t>(c));
    }
    for (std::uint32_t m = i + 1; m < j; ++m) {
      for (std::uint32_t a : partial_at_[cell(i, m)]) {
        for (std::uint32_t p : complete_at_[cell(m, j)])
          extend(a, p);
      }
    }
    // Every partial instance of this cell may close, every complete one may start a new
    // instance; both lists grow as we go (unary chains).
    const std::vector<std::uint32_t>& partials = partial_at_[cell(i, j)];
    const std::vector<std::uint32_t>& completes = complete_at_[cell(i, j)];
    for (std::size_t pc = 0, cc = 0; (pc < partials.size() || cc < completes.size()) && !over_;) {
      if (pc < partials.size()) {
        close(partials[pc++]);
      } else {
        project(completes[cc++]);
      }
    }
  }

  void add_lexical(const LexicalCandidate& c, std::uint32_t index) {
    Graph g = analysis::table_graph(t_, c.nodes_begin, c.nodes_count);
    StringId atom = c.value_node != kNone ? atoms_.intern(c.value) : kNone;
    GraphRef fs = unifier_.copy(g, {}, arena_, c.value_node, atom);
    add_complete(Complete{c.construction, c.begin, c.end, 0.0, fs, index, true});
  }

  // The constituents (global indices) a complete instance of `c` may fill as the first
  // filled constituent of a new instance.
  const std::vector<std::uint32_t>& firsts(ConstructionIndex c) {
    if (firsts_known_[c]) return firsts_[c];
    firsts_known_[c] = true;
    auto all = t_.all_constituents();
    for (std::uint32_t q = 0; q < all.size(); ++q) {
      const format::ConstructionRecord& owner = t_.construction(all[q].construction);
      if (usable(owner) && (all[q].predecessors & ~omissible(owner)) == 0 && fills(all[q], c)) {
        firsts_[c].push_back(q);
      }
    }
    return firsts_[c];
  }

  // Which constructions may fill a constituent is decided once per pair, on canonical
  // instances, as ICSI does (ecg-language.md 11.2): the table's filler sets. A lexical entry
  // can unify where its construction's canonical instance does not (its token constraints
  // overwrite the construction's) and is still no filler.
  bool fills(const format::ConstituentRecord& k, ConstructionIndex c) const {
    std::span<const std::uint64_t> bits = t_.fillers(k);
    return c / 64 < bits.size() && ((bits[c / 64] >> (c % 64)) & 1u) != 0;
  }

  std::uint64_t omissible(const format::ConstructionRecord& c) const {
    std::uint64_t m = 0;
    auto ks = t_.constituents(c);
    for (std::size_t k = 0; k < ks.size(); ++k) {
      if (ks[k].flags & format::kOmissible) m |= std::uint64_t{1} << k;
    }
    return m;
  }

  double omission_cost(const format::ConstructionRecord& c, std::uint64_t set) const {
    double cost = 0;
    auto ks = t_.constituents(c);
    for (std::size_t k = 0; k < ks.size(); ++k) {
      if ((set >> k) & 1u) cost += ks[k].omit_cost;
    }
    return cost;
  }

  void project(std::uint32_t p) {
    const ConstructionIndex child = completes_[p].cxn;
    for (std::uint32_t q : firsts(child)) {
      const format::ConstituentRecord& k = t_.all_constituents()[q];
      const std::uint32_t r = q - t_.construction(k.construction).constituents_begin;
      Partial start{
          k.construction, completes_[p].begin, completes_[p].begin, 0, 0, 0xff, 0.0, {}, kNone,
          kNone};
      fill(start, kNone, r, p);
    }
  }

  void extend(std::uint32_t a, std::uint32_t p) {
    const Partial from = partials_[a];
    const std::uint32_t count = t_.construction(from.cxn).constituents_count;
    for (std::uint32_t r = 0; r < count && !over_; ++r)
      fill(from, a, r, p);
  }

  // Fills constituent r of `from` (partial instance `from_id`, or a fresh instance when
  // kNone) with complete instance p, leaving out the open constituents that must precede r.
  void fill(const Partial& from, std::uint32_t from_id, std::uint32_t r, std::uint32_t p) {
    const format::ConstructionRecord& c = t_.construction(from.cxn);
    const format::ConstituentRecord& k = t_.constituents(c)[r];
    if ((from.closed >> r) & 1u) return;
    const std::uint64_t omitted = k.predecessors & ~from.closed;
    if ((omitted & ~omissible(c)) != 0) return;
    if (o_.strict_meets) {
      std::uint64_t m = k.meets_before & from.filled;
      if (m != 0 && (from.last == 0xff || ((m >> from.last) & 1u) == 0)) return;
    }
    const Complete child = completes_[p];
    if (!fills(k, child.cxn)) return;
    Graph parent = from_id == kNone ? analysis::table_graph(t_, c.nodes_begin, c.nodes_count)
                                    : arena_.view(from.fs);
    const std::uint32_t slot = analysis::follow(parent, 0, k.name);
    GraphRef fs;
    if (slot == kNone || !unifier_.unify(parent, slot, arena_.view(child.fs), {}, arena_, fs))
      return;
    const double w = omission_cost(c, omitted) + k.local_cost + k.expansion_cost;
    const std::uint64_t bit = std::uint64_t{1} << r;
    partials_.push_back(Partial{from.cxn, from_id == kNone ? child.begin : from.begin, child.end,
                                from.filled | bit, from.closed | omitted | bit,
                                static_cast<std::uint8_t>(r), from.cost + child.cost + w, fs,
                                from_id, p});
    partial_at_[cell(partials_.back().begin, child.end)].push_back(
        static_cast<std::uint32_t>(partials_.size() - 1));
    count_instance();
  }

  void close(std::uint32_t a) {
    const Partial x = partials_[a];
    const format::ConstructionRecord& c = t_.construction(x.cxn);
    const std::uint64_t open = ~x.closed & low_bits(c.constituents_count);
    if ((open & ~omissible(c)) != 0) return;
    if (x.prev == kNone && on_unary_chain(x.child, x.cxn)) return;
    add_complete(Complete{x.cxn, x.begin, x.end, x.cost + omission_cost(c, open), x.fs, a, false});
  }

  // Whether construction `cxn` is complete instance p or below it on a chain of instances
  // that each fill only one constituent (and so share p's span).
  bool on_unary_chain(std::uint32_t p, ConstructionIndex cxn) const {
    while (true) {
      const Complete& x = completes_[p];
      if (x.cxn == cxn) return true;
      if (x.lexical || partials_[x.from].prev != kNone) return false;
      p = partials_[x.from].child;
    }
  }

  void add_complete(const Complete& x) {
    completes_.push_back(x);
    complete_at_[cell(x.begin, x.end)].push_back(static_cast<std::uint32_t>(completes_.size() - 1));
    count_instance();
  }

  void count_instance() {
    if (completes_.size() + partials_.size() > o_.max_instances) over_ = true;
  }

  std::uint32_t add_tree(std::uint32_t p, std::string role,
                         std::vector<ConstructNode>& tree) const {
    const Complete& x = completes_[p];
    ConstructNode node;
    node.construction = x.cxn;
    node.begin = x.begin;
    node.end = x.end;
    node.role = std::move(role);
    if (x.lexical) node.candidate = static_cast<int>(x.from);
    tree.push_back(std::move(node));
    const auto index = static_cast<std::uint32_t>(tree.size() - 1);
    if (x.lexical) return index;
    std::vector<const Partial*> fills;
    for (std::uint32_t a = x.from; a != kNone; a = partials_[a].prev)
      fills.push_back(&partials_[a]);
    std::reverse(fills.begin(), fills.end());
    auto ks = t_.constituents(t_.construction(x.cxn));
    const std::uint64_t filled = partials_[x.from].filled;
    for (std::size_t r = 0; r < ks.size(); ++r) {
      if (((filled >> r) & 1u) == 0) tree[index].omitted.emplace_back(t_.str(ks[r].name));
    }
    for (const Partial* f : fills) {
      std::uint32_t child = add_tree(f->child, std::string(t_.str(ks[f->last].name)), tree);
      tree[index].children.push_back(child);
    }
    return index;
  }

  Analysis analysis_of(const std::vector<std::uint32_t>& roots, double cost) const {
    Analysis a;
    a.cost = cost;
    for (std::uint32_t p : roots) {
      a.roots.push_back(add_tree(p, "", a.tree));
      a.root_semspecs.push_back(to_semspec(t_, arena_.view(completes_[p].fs), atoms_));
    }
    a.semspec = a.root_semspecs.front();
    if (roots.size() == 1) a.root_semspecs.clear();
    return a;
  }

  void collect_complete(ReferenceResult& out) const {
    std::vector<std::uint32_t> found;
    for (std::uint32_t p : complete_at_[cell(0, n_)]) {
      if (completes_[p].cxn == t_.parameters().root) found.push_back(p);
    }
    std::stable_sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) {
      return completes_[a].cost > completes_[b].cost;
    });
    for (std::uint32_t p : found)
      out.costs.push_back(completes_[p].cost);
    for (std::uint32_t p : found) {
      if (completes_[p].cost < out.costs.front() - 1e-9 || out.best.size() >= kMaxTies) break;
      out.best.push_back(analysis_of({p}, completes_[p].cost));
    }
  }

  // The fast analyzer's partial cover: roots left to right, each word either inside a root
  // or skipped at kSkippedWordCost, every root after the first costing the penalty.
  void collect_partial(ReferenceResult& out) const {
    struct Best {
      double score = analysis::kImpossible;
      std::uint32_t from = kNone, root = kNone;
    };
    std::vector<Best> best(n_ + 1);
    best[0].score = 0;
    for (std::uint32_t j = 1; j <= n_; ++j) {
      best[j] = Best{best[j - 1].score + analysis::kSkippedWordCost, j - 1, kNone};
      for (std::uint32_t i = 0; i < j; ++i) {
        for (std::uint32_t p : complete_at_[cell(i, j)]) {
          if (completes_[p].cxn != t_.parameters().root) continue;
          double s = best[i].score + completes_[p].cost + penalty_;
          if (s > best[j].score) best[j] = Best{s, i, p};
        }
      }
    }
    std::vector<std::uint32_t> roots;
    for (std::uint32_t j = n_; j > 0; j = best[j].from) {
      if (best[j].root != kNone) roots.push_back(best[j].root);
    }
    if (roots.empty()) return;
    std::reverse(roots.begin(), roots.end());
    out.partial.push_back(analysis_of(roots, best[n_].score - penalty_));
  }

  static constexpr std::size_t kMaxTies = 32;
  double penalty_;
  const Table& t_;
  const ReferenceOptions& o_;
  std::uint32_t n_;
  analysis::AtomPool atoms_;
  analysis::Unifier unifier_;
  analysis::Arena arena_;
  std::vector<Complete> completes_;
  std::vector<Partial> partials_;
  std::vector<std::vector<std::uint32_t>> complete_at_, partial_at_;
  std::vector<std::vector<std::uint32_t>> firsts_;
  std::vector<bool> firsts_known_;
  bool over_ = false;
};

}  // namespace

ReferenceResult reference_analyze(const Table& table, const std::vector<Token>& tokens,
                                  const ReferenceOptions& options) {
  ReferenceResult out;
  out.tokens = tokens;
  if (tokens.empty()) {
    out.error = "the input has no words";
    return out;
  }
  if (tokens.size() > options.max_words) {
    out.error = "the reference analyzer takes at most " + std::to_string(options.max_words) +
                " tokens; the input has " + std::to_string(tokens.size());
    return out;
  }
  const std::uint32_t root = table.parameters().root;
  if (root == kNone || table.construction(root).nodes_count == 0) {
    out.error = "the grammar has no usable ROOT construction";
    return out;
  }
  Lexicalized lex = lexicalize(table, tokens);
  out.unknown_words = lex.unknown;
  double penalty = options.multi_root_penalty != 0 ? options.multi_root_penalty
                                                   : table.parameters().multi_root_penalty;
  Reference ref(table, options, static_cast<std::uint32_t>(tokens.size()),
                penalty > 0 ? -penalty : penalty);
  ref.run(lex, out);
  return out;
}

ReferenceResult reference_analyze(const Table& table, std::string_view utterance,
                                  const ReferenceOptions& options) {
  auto tokens = tokenize(utterance);
  if (!tokens) {
    ReferenceResult out;
    out.error = tokens.error().message;
    return out;
  }
  return reference_analyze(table, tokens.value(), options);
}

}  // namespace construe
