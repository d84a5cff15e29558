#include "construe/eval/compare.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "construe/eval/summary.hpp"

namespace construe::eval {
namespace {

using store::ItemRecord;
using store::Verdict;

bool held(Verdict v) {
  return v == Verdict::pass || v == Verdict::xpass;
}

Change change(const ItemRecord& r, std::string detail) {
  return Change{r.file, r.name, r.line, std::move(detail)};
}

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

std::string num(double v, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

const store::StageRecord* analysis_of(const ItemRecord& r, std::int64_t turn) {
  for (const store::StageRecord& s : r.stages) {
    if (s.turn == turn && s.stage == "analysis") return &s;
  }
  return nullptr;
}

// Per turn: number of analyses and best cost.
void compare_analyses(const ItemRecord& a, const ItemRecord& b, const CompareOptions& o,
                      Comparison& c) {
  std::string count_change, cost_change;
  for (const store::StageRecord& sa : a.stages) {
    if (sa.stage != "analysis") continue;
    const store::StageRecord* sb = analysis_of(b, sa.turn);
    if (!sb) continue;
    const std::string turn = "turn " + std::to_string(sa.turn + 1) + ": ";
    if (sa.analyses.value_or(0) != sb->analyses.value_or(0)) {
      count_change += (count_change.empty() ? "" : "; ") + turn +
                      std::to_string(sa.analyses.value_or(0)) + " -> " +
                      std::to_string(sb->analyses.value_or(0)) + " analyses";
    }
    if (sa.cost.has_value() != sb->cost.has_value() ||
        (sa.cost && std::fabs(*sa.cost - *sb->cost) > o.cost_epsilon)) {
      auto show = [](const std::optional<double>& v) {
        return v ? num(*v, 4) : std::string("none");
      };
      cost_change += (cost_change.empty() ? "" : "; ") + turn + "best cost " + show(sa.cost) +
                     " -> " + show(sb->cost);
    }
  }
  if (!count_change.empty()) c.analyses.push_back(change(b, count_change));
  if (!cost_change.empty()) c.cost.push_back(change(b, cost_change));
}

void compare_time(const ItemRecord& a, const ItemRecord& b, const CompareOptions& o,
                  Comparison& c) {
  const double ta = a.time_us, tb = b.time_us;
  if (std::fabs(tb - ta) < o.min_time_us || ta <= 0 || tb <= 0) return;
  const std::string detail = num(ta / 1000.0, 2) + " ms -> " + num(tb / 1000.0, 2) + " ms";
  if (tb >= ta * o.time_ratio) c.slower.push_back(change(b, detail));
  if (ta >= tb * o.time_ratio) c.faster.push_back(change(b, detail));
}

void section(std::ostringstream& out, const std::string& title, const std::vector<Change>& list) {
  out << title << ": " << list.size() << '\n';
  for (const Change& ch : list) {
    out << "  " << display_path(ch.file) << ':' << ch.line << ": " << ch.name << '\n';
    if (!ch.detail.empty()) {
      std::string d = ch.detail;
      if (d.rfind(ch.file, 0) == 0) d = display_path(ch.file) + d.substr(ch.file.size());
      out << "      " << d << '\n';
    }
  }
}

std::string describe(const store::RunInfo& r) {
  return "run " + std::to_string(r.id) + " (" + r.started + ", table " +
         r.table_checksum.substr(0, 12) + ", " + std::to_string(r.items_done) + " items" +
         (r.complete ? "" : ", incomplete") + ")";
}

}  // namespace

Comparison compare_runs(const std::vector<ItemRecord>& a, const std::vector<ItemRecord>& b,
                        const CompareOptions& options) {
  std::map<std::pair<std::string, std::string>, const ItemRecord*> in_b;
  for (const ItemRecord& r : b)
    in_b[{r.file, r.name}] = &r;
  Comparison c;
  std::map<std::pair<std::string, std::string>, bool> seen;
  for (const ItemRecord& ra : a) {
    seen[{ra.file, ra.name}] = true;
    auto it = in_b.find({ra.file, ra.name});
    if (it == in_b.end()) {
      c.only_a.push_back(change(ra, ""));
      continue;
    }
    const ItemRecord& rb = *it->second;
    if (ra.verdict == Verdict::skip || rb.verdict == Verdict::skip) continue;
    if (held(ra.verdict) && !held(rb.verdict)) c.broke.push_back(change(rb, first_line(rb.why)));
    if (!held(ra.verdict) && held(rb.verdict)) c.fixed.push_back(change(rb, ""));
    compare_analyses(ra, rb, options, c);
    compare_time(ra, rb, options, c);
  }
  for (const ItemRecord& rb : b) {
    if (!seen.count({rb.file, rb.name})) c.only_b.push_back(change(rb, ""));
  }
  return c;
}

std::string format_comparison(const Comparison& c, const store::RunInfo& a,
                              const store::RunInfo& b) {
  std::ostringstream out;
  out << "A: " << describe(a) << "\nB: " << describe(b) << "\n\n";
  section(out, "passed in A, fail in B", c.broke);
  section(out, "failed in A, pass in B", c.fixed);
  section(out, "number of analyses changed", c.analyses);
  section(out, "best cost changed", c.cost);
  section(out, "slower", c.slower);
  section(out, "faster", c.faster);
  if (!c.only_a.empty()) section(out, "only in A", c.only_a);
  if (!c.only_b.empty()) section(out, "only in B", c.only_b);
  out << '\n'
      << c.broke.size() << " broke, " << c.fixed.size() << " fixed, " << c.analyses.size()
      << " with other analysis counts, " << c.cost.size() << " with other costs, "
      << c.slower.size() << " slower, " << c.faster.size() << " faster\n";
  return out.str();
}

}  // namespace construe::eval
