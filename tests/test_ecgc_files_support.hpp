// Helpers for the tests of the non-.grm readers and the loader: parsing text held in a
// string, temporary project folders, and diagnostics as `check-id line` lines.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ecgc/diagnostic.hpp"
#include "ecgc/source.hpp"
#include "support/files.hpp"

namespace files_test {

// One file's text in its own SourceManager, with the diagnostics its reader reports.
struct Parsed {
  ecgc::SourceManager sources;
  ecgc::Diagnostics diags;
  ecgc::FileId file;
};

inline ecgc::FileId add(Parsed& p, std::string text, std::string path = "test.txt") {
  p.file = p.sources.add(std::move(path), std::move(text));
  return p.file;
}

// `check-id line` for diagnostics in the first file, `check-id name:line` for others, in the
// sorted order the CLI prints.
inline std::vector<std::string> summary(ecgc::Diagnostics& diags,
                                        const ecgc::SourceManager& sources,
                                        ecgc::FileId main = ecgc::FileId{0}) {
  diags.sort_and_dedupe(sources);
  std::vector<std::string> out;
  for (const ecgc::Diagnostic& d : diags.items()) {
    ecgc::LineCol lc = sources.line_col(d.span);
    std::string where = std::to_string(lc.line);
    if (!(d.span.file == main)) {
      where = std::filesystem::path(std::string(sources.path(d.span.file))).filename().string() +
              ":" + where;
    }
    out.push_back(std::string(ecgc::check_name(d.check)) + " " + where);
  }
  return out;
}

inline std::vector<std::string> summary(Parsed& p) {
  return summary(p.diags, p.sources, p.file);
}

inline std::size_t count_check(const ecgc::Diagnostics& diags, ecgc::CheckRef check) {
  std::size_t n = 0;
  for (const ecgc::Diagnostic& d : diags.items())
    n += d.check == check.check() ? 1 : 0;
  return n;
}

using test_support::TempDir;

inline std::string shared_grammars() {
  return std::string(CONSTRUE_SHARED_DIR) + "/ecg-grammars";
}

inline bool have_shared_grammars() {
  return std::filesystem::exists(shared_grammars() + "/compRobots.prefs");
}

}  // namespace files_test
