#include "construe/eval/summary.hpp"

#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace construe::eval {
namespace {

namespace fs = std::filesystem;

struct StageTotals {
  long checks = 0, failed = 0, runs = 0;
  double time_us = 0;
};

int stage_index(const std::string& s) {
  for (int i = 0; i < 5; ++i) {
    if (s == store::kStages[i]) return i;
  }
  return -1;
}

}  // namespace

Totals totals(const std::vector<store::ItemRecord>& items) {
  Totals t;
  for (const store::ItemRecord& i : items) {
    switch (i.verdict) {
      case store::Verdict::pass:
        ++t.passed;
        break;
      case store::Verdict::fail:
        ++t.failed;
        break;
      case store::Verdict::skip:
        ++t.skipped;
        break;
      case store::Verdict::xfail:
        ++t.xfail;
        break;
      case store::Verdict::xpass:
        ++t.xpass;
        break;
    }
    for (const store::StageRecord& s : i.stages)
      t.utterances += s.stage == "analysis";
  }
  return t;
}

std::string display_path(const std::string& path) {
  std::error_code ec;
  fs::path rel = fs::proximate(path, fs::current_path(ec), ec);
  if (ec || rel.empty() || *rel.begin() == "..") return path;
  return rel.string();
}

std::string format_failures(const std::vector<store::ItemRecord>& items) {
  std::ostringstream out;
  for (const store::ItemRecord& i : items) {
    if (i.verdict != store::Verdict::fail && i.verdict != store::Verdict::xpass) continue;
    out << (i.verdict == store::Verdict::fail ? "FAIL " : "XPASS ") << display_path(i.file) << ':'
        << i.line << ": " << i.name << '\n';
    std::istringstream why(i.why);
    for (std::string line; std::getline(why, line);) {
      // The stored lines name the file absolutely; show it as the item's header does.
      if (line.rfind(i.file, 0) == 0) line = display_path(i.file) + line.substr(i.file.size());
      out << "    " << line << '\n';
    }
  }
  return out.str();
}

std::string format_stage_table(const std::vector<store::ItemRecord>& items) {
  std::array<StageTotals, 5> st{};
  for (const store::ItemRecord& i : items) {
    for (const store::StageRecord& s : i.stages) {
      int k = stage_index(s.stage);
      if (k < 0) continue;
      st[k].checks += s.checks;
      st[k].failed += s.failed;
      st[k].time_us += s.time_us;
      ++st[k].runs;
    }
  }
  std::ostringstream out;
  out << std::left << std::setw(10) << "stage" << std::right << std::setw(8) << "checks"
      << std::setw(8) << "failed" << std::setw(8) << "turns" << std::setw(12) << "total ms"
      << std::setw(12) << "us/turn" << '\n';
  out << std::fixed;
  for (int k = 0; k < 5; ++k) {
    out << std::left << std::setw(10) << store::kStages[k] << std::right << std::setw(8)
        << st[k].checks << std::setw(8) << st[k].failed << std::setw(8) << st[k].runs;
    const bool timed =
        k == 0 || k == 2 || k == 3;  // semspec is built by the analyzer; world by the solver
    if (timed && st[k].runs > 0) {
      out << std::setw(12) << std::setprecision(1) << st[k].time_us / 1000.0 << std::setw(12)
          << std::setprecision(1) << st[k].time_us / static_cast<double>(st[k].runs);
    } else {
      out << std::setw(12) << "-" << std::setw(12) << "-";
    }
    out << '\n';
  }
  return out.str();
}

std::string format_totals(const Totals& t) {
  std::ostringstream out;
  out << t.passed << " passed, " << t.failed + t.xpass << " failed";
  std::vector<std::string> extra;
  if (t.skipped) extra.push_back(std::to_string(t.skipped) + " skipped");
  if (t.xfail)
    extra.push_back(std::to_string(t.xfail) + " expected failure" + (t.xfail > 1 ? "s" : ""));
  if (t.xpass) extra.push_back(std::to_string(t.xpass) + " unexpectedly passing");
  if (!extra.empty()) {
    out << " (";
    for (std::size_t i = 0; i < extra.size(); ++i)
      out << (i ? ", " : "") << extra[i];
    out << ')';
  }
  return out.str();
}

Progress::Progress(std::size_t total)
    : total_(total), enabled_(isatty(STDERR_FILENO) != 0 && total > 0) {}

void Progress::update(std::size_t done, std::size_t failed) {
  if (!enabled_) return;
  const int width = 40;
  const int filled =
      static_cast<int>(static_cast<double>(done) / static_cast<double>(total_) * width);
  if (filled == last_width_ && done != total_ && done % 16 != 0) return;
  last_width_ = filled;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu items, %zu failed",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total_,
               failed);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%s\r", std::string(80, ' ').c_str());
  std::fflush(stderr);
}

}  // namespace construe::eval
