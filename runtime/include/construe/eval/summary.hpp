// The report `ecg eval` prints: the failing items with what was expected and what came
// out, a table of checks, failures and time per stage, and the last line
// `N passed, N failed`. It is computed from the stored records, so a resumed run reports
// the totals of the whole run.
#pragma once

#include <string>
#include <vector>

#include "construe/store/store.hpp"

namespace construe::eval {

struct Totals {
  int passed = 0, failed = 0, skipped = 0, xfail = 0, xpass = 0;
  int utterances = 0;
};
Totals totals(const std::vector<store::ItemRecord>& items);

// A path for messages: relative to the current folder when it is below it.
std::string display_path(const std::string& path);

std::string format_failures(const std::vector<store::ItemRecord>& items);
std::string format_stage_table(const std::vector<store::ItemRecord>& items);
// "229 passed, 2 failed (3 skipped, 1 expected failure)"; an :expected-failure item that
// passes counts as failed, so that the attribute gets removed.
std::string format_totals(const Totals& t);

// A progress bar on standard error when it is a terminal; silent otherwise.
class Progress {
 public:
  explicit Progress(std::size_t total);
  void update(std::size_t done, std::size_t failed);
  void finish();

 private:
  std::size_t total_;
  bool enabled_;
  int last_width_ = -1;
};

}  // namespace construe::eval
