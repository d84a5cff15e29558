// Helpers for the construction-table tests (tests/test_table*.cpp): grammars built in
// process (cached per prefs file, since the ICSI ones take a second each), raw access to a
// table's header and section directory for tests that damage it on purpose, and running
// the ecgc binary.
#pragma once

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "construe/table/table.hpp"
#include "construe/table_format.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"
#include "support/process.hpp"

namespace table_test {

namespace fs = std::filesystem;
namespace fmt = construe::format;

inline std::string shared_grammars() {
  return std::string(CONSTRUE_SHARED_DIR) + "/ecg-grammars";
}
inline std::string tiny_prefs() {
  return std::string(CONSTRUE_SOURCE_DIR) + "/tests/data/table/tiny/tiny.prefs";
}
// The project's own grammars (grammars/<name>/<name>.prefs) and where the build puts them.
inline std::string project_prefs(const std::string& name) {
  return std::string(CONSTRUE_SOURCE_DIR) + "/grammars/" + name + "/" + name + ".prefs";
}
inline std::string project_table(const std::string& name) {
  return std::string(CONSTRUE_BINARY_DIR) + "/share/" + name + ".ecgt";
}
inline const std::array<std::string, 2> kProjectGrammars{"en-robot", "es-robot"};

#define SKIP_WITHOUT(path)                                                                    \
  if (!std::filesystem::exists(path)) {                                                       \
    WARN("skipped: " << (path) << " is absent (the ICSI grammars: set CONSTRUE_SHARED_DIR)"); \
    return;                                                                                   \
  }

// A grammar through the whole front end and the lowering. Kept behind a pointer: the
// grammar refers into the project, which must not move.
struct Built {
  ecgc::Project project;
  ecgc::Grammar grammar;
  ecgc::Diagnostics diags;
  std::vector<std::byte> bytes;
  bool ok = false;
  std::string messages;  // the diagnostics as ecgc prints them
};

inline std::unique_ptr<Built> build(const std::string& prefs) {
  auto b = std::make_unique<Built>();
  std::optional<ecgc::Project> project = ecgc::load_project(prefs, b->diags);
  if (!project) return b;
  b->project = std::move(*project);
  b->grammar = ecgc::resolve(b->project, b->diags);
  ecgc::TableSummary summary;
  if (!b->diags.has_errors())
    b->bytes = ecgc::build_table(b->grammar, b->project, b->diags, summary);
  b->ok = !b->diags.has_errors() && !b->bytes.empty();
  if (!b->ok) {
    std::ostringstream out;
    ecgc::print_text(out, b->diags, b->project.sources);
    b->messages = out.str();
  }
  return b;
}

// Built once per test executable and prefs file.
inline const Built& built(const std::string& prefs) {
  static std::map<std::string, std::unique_ptr<Built>> cache;
  std::unique_ptr<Built>& slot = cache[prefs];
  if (!slot) slot = build(prefs);
  INFO(slot->messages);
  REQUIRE(slot->ok);
  return *slot;
}

inline construe::Table load(std::vector<std::byte> bytes) {
  auto t = construe::Table::from_bytes(std::move(bytes));
  INFO((t ? std::string() : t.error().message));
  REQUIRE(t);
  return std::move(t).value();
}

// ---- raw access to a table's bytes ---------------------------------------------------

template <class T>
T read_at(const std::vector<std::byte>& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}
template <class T>
void write_at(std::vector<std::byte>& bytes, std::size_t offset, const T& v) {
  std::memcpy(bytes.data() + offset, &v, sizeof v);
}
inline fmt::Header header_of(const std::vector<std::byte>& bytes) {
  return read_at<fmt::Header>(bytes, 0);
}
inline fmt::SectionEntry section_of(const std::vector<std::byte>& bytes, fmt::SectionId id) {
  return read_at<fmt::SectionEntry>(
      bytes, sizeof(fmt::Header) + (static_cast<std::size_t>(id) - 1) * sizeof(fmt::SectionEntry));
}
// The offset of record `i` of a section.
inline std::size_t record_offset(const std::vector<std::byte>& bytes, fmt::SectionId id,
                                 std::size_t i) {
  fmt::SectionEntry e = section_of(bytes, id);
  return static_cast<std::size_t>(e.offset) + i * e.record_size;
}
// Stores the checksum of the bytes as they are now, so that the loader looks past it.
inline void rechecksum(std::vector<std::byte>& bytes) {
  if (bytes.size() < sizeof(fmt::Header)) return;
  write_at(bytes, offsetof(fmt::Header, checksum), construe::table_checksum(bytes));
}

// ---- files and processes --------------------------------------------------------------

inline std::vector<std::byte> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> out(chars.size());
  if (!chars.empty()) std::memcpy(out.data(), chars.data(), chars.size());
  return out;
}
inline void write_file(const std::string& path, const std::vector<std::byte>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// A fresh empty folder under the build tree, named for the test.
// The scratch folders of this process, removed when it exits.
struct ScratchDirs {
  std::vector<fs::path> dirs;
  ScratchDirs() = default;
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;
  ~ScratchDirs() {
    for (const fs::path& d : dirs) {
      std::error_code ignored;
      fs::remove_all(d, ignored);
    }
  }
};

// A folder of this test process's own: ctest runs the cases of one file as parallel
// processes, and a shared folder would be emptied under another case's feet.
inline std::string scratch_dir(const std::string& name) {
  static ScratchDirs made;
  fs::path dir = fs::path(CONSTRUE_BINARY_DIR) / "test-scratch" /
                 ("table-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  made.dirs.push_back(dir);
  return dir.string();
}

struct Run {
  int status = -1;     // exit status
  std::string output;  // stdout and stderr together
};

// Runs `ecgc ARGS`, a command line split into words (quote words with shell_quote).
inline Run run_ecgc(const std::string& args) {
  const test_support::Ran ran = test_support::run_line(ECGC_PATH, args);
  return Run{ran.status, ran.merged()};
}

// One word of a run_ecgc command line, whatever it holds.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace table_test
