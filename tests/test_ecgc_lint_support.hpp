// Helpers for the lint tests: golden files of diagnostics (format: tests/lint/README.md),
// diagnostics summarised as `check-id FILE:LINE`, and running the ecgc binary.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ecgc/diagnostic.hpp"
#include "ecgc/source.hpp"
#include "support/files.hpp"
#include "support/process.hpp"
#include "test_ecgc_files_support.hpp"

namespace lint_test {

namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

inline const fs::path kLintDir = fs::path(CONSTRUE_SOURCE_DIR) / "tests/lint";

// The diagnostic lines of a golden file: blank lines and `#` comments dropped.
inline Strings read_expected(const fs::path& path) {
  std::ifstream in(path);
  Strings out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    out.push_back(line);
  }
  return out;
}

// `path` relative to `base`, both made absolute and lexically normal first.
inline std::string relative_to(const std::string& path, const fs::path& base) {
  fs::path p = fs::absolute(path).lexically_normal();
  fs::path b = fs::absolute(base).lexically_normal();
  return p.lexically_relative(b).generic_string();
}

// `check-id FILE:LINE` per diagnostic, FILE relative to `base` (`-` for no file), in the
// order ecgc prints them.
inline Strings summary(ecgc::Diagnostics& diags, const ecgc::SourceManager& sources,
                       const fs::path& base) {
  diags.sort_and_dedupe(sources);
  Strings out;
  for (const ecgc::Diagnostic& d : diags.items()) {
    std::string file = d.span.file.valid()
                           ? relative_to(std::string(sources.path(d.span.file)), base)
                           : std::string("-");
    out.push_back(std::string(ecgc::check_name(d.check)) + " " + file + ":" +
                  std::to_string(sources.line_col(d.span).line));
  }
  return out;
}

inline std::string check_of(const std::string& summary_line) {
  return summary_line.substr(0, summary_line.find(' '));
}

using test_support::slurp;

struct Run {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string out, err;
};

inline std::string ecgc_binary() {
  return std::string(CONSTRUE_BINARY_DIR) + "/bin/ecgc";
}

// Runs `ecgc ARGS...` with stdout and stderr captured.
inline Run run_ecgc(const Strings& args, const files_test::TempDir&) {
  const test_support::Ran ran = test_support::run(ecgc_binary(), args);
  return Run{ran.status, ran.out, ran.err};
}

}  // namespace lint_test
