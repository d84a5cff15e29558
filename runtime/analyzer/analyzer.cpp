#include "construe/analyzer/analyzer.hpp"

#include <algorithm>
#include <cmath>

#include "search.hpp"

namespace construe {

using analysis::kNone;

struct Analyzer::Workspace {
  explicit Workspace(const Table& t) : grammar(t), atoms(t), memory(t, atoms) {}
  analysis::GrammarIndex grammar;
  analysis::AtomPool atoms;
  analysis::DeriverMemory memory;  // reused by every analysis: no growing it anew each time
  analysis::Chart chart, robust_chart;
  Lexicalized lex;
};

Analyzer::Analyzer(const Table& table, AnalyzerOptions options)
    : table_(&table), options_(options), work_(std::make_unique<Workspace>(table)) {
  if (options_.num_analyses <= 0) options_.num_analyses = table.parameters().num_analyses;
  if (options_.multi_root_penalty == 0)
    options_.multi_root_penalty = table.parameters().multi_root_penalty;
  if (options_.multi_root_penalty > 0) options_.multi_root_penalty = -options_.multi_root_penalty;
  options_error_ = check_options(options_);
}

Analyzer::~Analyzer() = default;
Analyzer::Analyzer(Analyzer&&) noexcept = default;
Analyzer& Analyzer::operator=(Analyzer&&) noexcept = default;

namespace {

SemSpec semspec_of(const Table& t, const analysis::Graph& g, const analysis::AtomPool& atoms) {
  std::vector<SemSpec::Node> nodes(g.node_count);
  for (std::uint32_t i = 0; i < g.node_count; ++i) {
    const analysis::Node& n = g.nodes[i];
    SemSpec::Node& out = nodes[i];
    out.type = n.type;
    out.flags = n.flags;
    if (n.atom != kNone) out.value = std::string(atoms.str(n.atom));
    const auto arcs = analysis::arcs_of(g, i);
    out.roles.assign(arcs.size(), {});  // one allocation per node, not one per doubling
    for (std::size_t r = 0; r < arcs.size(); ++r)
      out.roles[r] = {arcs[r].role, arcs[r].target};
  }
  return SemSpec(t, std::move(nodes));
}

Analysis make_analysis(const Table& t, analysis::Deriver& d, std::uint32_t item,
                       const analysis::Deriver::Derivation& derivation,
                       const analysis::AtomPool& atoms, bool with_semspec) {
  Analysis a;
  a.cost = derivation.score;
  a.roots.push_back(d.tree(item, derivation, a.tree));
  if (with_semspec) a.semspec = semspec_of(t, d.arena().view(d.replay(item, derivation)), atoms);
  return a;
}

// The chart's inside score of an item bounds every derivation of it from above (the
// derivations only lose what fails to unify); the slack covers sums taken in another order.
constexpr double kBoundSlack = 1e-6;

double elapsed_us(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

AnalysisResult Analyzer::analyze(std::string_view utterance) {
  auto tokens = tokenize(utterance);
  if (!tokens) {
    AnalysisResult r;
    r.error = tokens.error().message;
    return r;
  }
  return analyze(std::move(tokens).value());
}

AnalysisResult Analyzer::analyze(const std::vector<Token>& tokens) {
  return analyze(std::vector<Token>(tokens));
}

AnalysisResult Analyzer::analyze(std::vector<Token>&& input) {
  const auto t0 = std::chrono::steady_clock::now();
  AnalysisResult result;
  result.tokens = std::move(input);
  const std::vector<Token>& tokens = result.tokens;
  const Table& t = *table_;
  if (tokens.empty()) {
    result.error = "the input has no words";
    return result;
  }
  if (!options_error_.empty()) {
    result.error = options_error_;
    return result;
  }
  if (tokens.size() > static_cast<std::size_t>(options_.max_words)) {
    result.error = "the input has " + std::to_string(tokens.size()) + " tokens; the limit is " +
                   std::to_string(options_.max_words) + " (--max-words)";
    return result;
  }
  Workspace& w = *work_;
  Lexicalized& lex = w.lex;
  lexicalize(t, tokens, lex);
  result.unknown_words = lex.unknown;
  w.atoms.clear();
  w.chart.clear();
  analysis::SearchContext ctx{t, options_, w.grammar,
                              t0 + std::chrono::milliseconds(options_.timeout_ms)};
  result.error = analysis::build_chart(ctx, lex, false, w.chart);
  if (w.chart.stopped_by) result.stopped_by = w.chart.stopped_by;
  const auto n = static_cast<std::uint32_t>(tokens.size());
  if (result.error.empty()) {
    analysis::Deriver deriver(ctx, w.chart, w.atoms, w.memory);
    std::uint32_t root = analysis::find_root(w.chart, t, 0, n);
    const auto with_semspecs = static_cast<std::uint32_t>(
        options_.semspecs > 0 ? options_.semspecs : options_.num_analyses);
    for (std::uint32_t k = 0;
         root != kNone && k < static_cast<std::uint32_t>(options_.num_analyses); ++k) {
      const analysis::Deriver::Derivation* d = deriver.get(root, k);
      if (!d) break;
      result.analyses.push_back(make_analysis(t, deriver, root, *d, w.atoms, k < with_semspecs));
    }
    result.ok = !result.analyses.empty();
    result.candidates = std::move(w.chart.candidates);  // the chart is cleared before reuse
    result.stats.unifications += deriver.unifications();
    result.stats.failed_unifications += deriver.failures();
    if (deriver.stopped_by()) result.stopped_by = deriver.stopped_by();
    if (!result.ok && deriver.budget_exhausted()) {
      result.error = "the analysis stopped at its limit of " +
                     std::to_string(options_.max_unifications) + " unifications or " +
                     std::to_string(options_.timeout_ms) + " ms";
    }
  }
  result.stats.items += w.chart.items.size();
  result.stats.edges += w.chart.edges.size();
  if (!result.ok && result.error.empty() && options_.partial) {
    // No analysis spans the input: the best cover by several roots, left to right.
    w.robust_chart.clear();
    std::string error = analysis::build_chart(ctx, lex, true, w.robust_chart);
    if (w.robust_chart.stopped_by) result.stopped_by = w.robust_chart.stopped_by;
    result.stats.items += w.robust_chart.items.size();
    result.stats.edges += w.robust_chart.edges.size();
    if (!error.empty()) {
      result.error = error;
    } else {
      analysis::Deriver deriver(ctx, w.robust_chart, w.atoms, w.memory);
      struct Best {
        double score = analysis::kImpossible;
        std::uint32_t from = kNone, item = kNone;  // item kNone: the word is skipped
      };
      std::vector<Best> best(n + 1);
      best[0].score = 0;
      for (std::uint32_t j = 1; j <= n; ++j) {
        best[j] = Best{best[j - 1].score + analysis::kSkippedWordCost, j - 1, kNone};
        if (ctx.timed_out()) {
          result.stopped_by = "timeout";  // the rest of the words are left out
          continue;
        }
        for (std::uint32_t i = 0; i < j; ++i) {
          if (best[i].score <= analysis::kImpossible) continue;
          std::uint32_t root = analysis::find_root(w.robust_chart, t, i, j);
          if (root == kNone) continue;
          // A root that could not beat the best cover so far even at its bound is not drawn.
          const double bound =
              best[i].score + w.robust_chart.items[root].inside + options_.multi_root_penalty;
          if (bound < best[j].score - kBoundSlack) continue;
          const analysis::Deriver::Derivation* d = deriver.get(root, 0);
          if (!d) continue;
          double s = best[i].score + d->score + options_.multi_root_penalty;
          if (s > best[j].score) best[j] = Best{s, i, root};
        }
      }
      std::vector<std::pair<std::uint32_t, std::uint32_t>> cover;  // (start, item)
      for (std::uint32_t j = n; j > 0;) {
        const Best& b = best[j];
        if (b.item == kNone) {
          result.left_out.push_back(j - 1);
        } else {
          cover.emplace_back(b.from, b.item);
          if (j - b.from == 1) result.left_out.push_back(b.from);
        }
        j = b.from;
      }
      std::reverse(cover.begin(), cover.end());
      std::sort(result.left_out.begin(), result.left_out.end());
      if (!cover.empty()) {
        Analysis a;
        a.cost = best[n].score - options_.multi_root_penalty;  // the first root costs nothing extra
        for (const auto& [start, item] : cover) {
          const analysis::Deriver::Derivation* d = deriver.get(item, 0);
          a.roots.push_back(deriver.tree(item, *d, a.tree));
          a.root_semspecs.push_back(
              semspec_of(t, deriver.arena().view(deriver.replay(item, *d)), w.atoms));
        }
        // The meaning of the widest root stands for the whole.
        std::size_t widest = 0;
        for (std::size_t r = 1; r < a.roots.size(); ++r) {
          const ConstructNode& x = a.tree[a.roots[r]];
          const ConstructNode& y = a.tree[a.roots[widest]];
          if (x.end - x.begin > y.end - y.begin) widest = r;
        }
        a.semspec = a.root_semspecs[widest];
        result.analyses.push_back(std::move(a));
        result.partial = true;
        result.candidates = std::move(w.robust_chart.candidates);
      }
      if (deriver.stopped_by()) result.stopped_by = deriver.stopped_by();
      result.stats.unifications += deriver.unifications();
      result.stats.failed_unifications += deriver.failures();
    }
  }
  if (result.analyses.empty() && result.error.empty()) {
    // Every answer without an analysis says why.
    result.uncovered = result.stopped_by.empty();
    result.error = !result.stopped_by.empty()
                       ? "the analysis stopped at its " + result.stopped_by + " limit"
                       : "no construction of the grammar covers any part of the input";
  }
  result.stats.microseconds = elapsed_us(t0);
  return result;
}

std::string check_options(const AnalyzerOptions& o) {
  auto range = [](const char* option, long long value, long long lo, long long hi) {
    if (value >= lo && value <= hi) return std::string();
    return std::string(option) + " must be between " + std::to_string(lo) + " and " +
           std::to_string(hi) + ", got " + std::to_string(value);
  };
  for (std::string e : {range("--max-words", o.max_words, 1, kMaxWordsCeiling),
                        range("--timeout", o.timeout_ms, 0, kMaxTimeoutMs),
                        range("--n", o.num_analyses, 0, kMaxNumAnalyses),
                        range("semspecs", o.semspecs, 0, kMaxNumAnalyses)}) {
    if (!e.empty()) return e;
  }
  return "";
}

std::vector<std::string> unknown_word_messages(const AnalysisResult& r) {
  std::vector<std::string> out;
  for (std::uint32_t p : r.unknown_words) {
    out.push_back("unknown word '" + r.tokens[p].text + "' at position " + std::to_string(p + 1));
  }
  return out;
}

}  // namespace construe
