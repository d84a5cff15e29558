// `ecg compare`: what changed between two stored runs — the [incr tsdb()] questions after a
// grammar change: which items broke, which got fixed, which now have a different number of
// analyses or best cost, which got much slower or faster.
#pragma once

#include <string>
#include <vector>

#include "construe/store/store.hpp"

namespace construe::eval {

struct CompareOptions {
  double time_ratio = 2.0;      // an item's time changed when it grew or shrank by this factor
  double min_time_us = 1000.0;  // ... and by at least this much (timer noise on tiny items)
  double cost_epsilon = 1e-6;
};

struct Change {
  std::string file, name;
  std::int64_t line = 0;
  std::string detail;  // what changed, one line
};

struct Comparison {
  std::vector<Change> broke, fixed, analyses, cost, slower, faster, only_a, only_b;
};

// Items are matched by file and name. "Held" means every expectation held (pass, or an
// :expected-failure item that passes); skipped items are not compared.
Comparison compare_runs(const std::vector<store::ItemRecord>& a,
                        const std::vector<store::ItemRecord>& b, const CompareOptions& options);

std::string format_comparison(const Comparison& c, const store::RunInfo& a,
                              const store::RunInfo& b);

}  // namespace construe::eval
