// Hostile grammars through the ecgc binary: a string literal that is not UTF-8 (it passed and
// then aborted the runtime), a construction over the table's 64 constituents (build refused
// it, lint did not), a prefs file reaching outside its folder (allowed, and listed by
// `lint --summary`), a symbolic link loop and a FIFO among the grammar files (errors with the
// path, not hangs), a build killed while writing (no temporary file left), and a line longer
// than kMaxLineBytes in each file kind (refused at its line and column).
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <fstream>

#include "test_hostile_support.hpp"

using hostile::fs::path;

namespace {

const path kTiny = path(CONSTRUE_SOURCE_DIR) / "tests/data/table/tiny";

// A copy of the tiny grammar in a fresh folder; returns its prefs file.
path tiny_copy(const path& dir) {
  for (const auto& e : hostile::fs::directory_iterator(kTiny))
    hostile::fs::copy_file(e.path(), dir / e.path().filename());
  return dir / "tiny.prefs";
}

void append(const path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::app) << text;
}

void replace_in(const path& file, const std::string& from, const std::string& to) {
  std::string text = hostile::slurp(file);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

hostile::Ran ecgc(const std::vector<std::string>& args) {
  std::vector<std::string> argv{hostile::binary("ecgc").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return hostile::run(argv);
}

}  // namespace

TEST_CASE("a string literal that is not UTF-8 is an error for lint and build", "[ecgc][hostile]") {
  const path dir = hostile::scratch("latin1_literal");
  const path prefs = tiny_copy(dir);
  replace_in(dir / "tiny.grm", "self.f.orth <-- \"moves\"", "self.f.orth <-- \"mov\xe9s\"");
  const hostile::Ran lint = ecgc({"lint", prefs.string()});
  CHECK(lint.status == 1);
  CHECK(lint.err.find("error: bytes that are not valid UTF-8 in a string literal [invalid-utf8]") !=
        std::string::npos);
  const hostile::Ran build = ecgc({"build", prefs.string(), "-o", (dir / "t.ecgt").string()});
  CHECK(build.status == 1);
  CHECK_FALSE(hostile::fs::exists(dir / "t.ecgt"));
  hostile::fs::remove_all(dir);
}

TEST_CASE("lint reports a construction over 64 constituents as build does", "[ecgc][hostile]") {
  const path dir = hostile::scratch("wide");
  const path prefs = tiny_copy(dir);
  std::string wide = "\nconstruction Wide\n  constructional\n    constituents\n";
  for (int i = 0; i < 65; ++i)
    wide += "      k" + std::to_string(i) + ": The\n";
  append(dir / "tiny.grm", wide);
  const std::string message =
      "construction 'Wide' has 65 constituents; the table orders at "
      "most 64 [too-many-constituents]";
  const hostile::Ran lint = ecgc({"lint", prefs.string()});
  CHECK(lint.status == 1);
  CHECK(lint.err.find(message) != std::string::npos);
  const hostile::Ran build = ecgc({"build", prefs.string(), "-o", (dir / "t.ecgt").string()});
  CHECK(build.status == 1);
  CHECK(build.err.find(message) != std::string::npos);
  hostile::fs::remove_all(dir);
}

TEST_CASE("lint --summary lists every file read and marks those outside the folder",
          "[ecgc][hostile]") {
  const path dir = hostile::scratch("outside");
  const path home = dir / "grammar", elsewhere = dir / "elsewhere";
  hostile::fs::create_directories(home);
  hostile::fs::create_directories(elsewhere);
  const path prefs = tiny_copy(home);
  hostile::fs::rename(home / "tiny.grm", elsewhere / "tiny.grm");
  replace_in(prefs, "IMPORT_PATHS ::==\n  .\n", "IMPORT_PATHS ::==\n  ../elsewhere\n");
  const hostile::Ran r = ecgc({"lint", prefs.string(), "--summary"});
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(r.err.find("7 file(s) read, 1 outside the grammar's folder:\n") != std::string::npos);
  CHECK(r.err.find("  " + (home / "tiny.ont").string() + "\n") != std::string::npos);
  CHECK(r.err.find("  " + (elsewhere / "tiny.grm").string() + "  (outside " + home.string() + ": " +
                   (elsewhere / "tiny.grm").string() + ")\n") != std::string::npos);
  hostile::fs::remove_all(dir);
}

TEST_CASE("a symbolic link loop and a FIFO among grammar files are errors with the path",
          "[ecgc][hostile]") {
  const path dir = hostile::scratch("loops");
  const path prefs = tiny_copy(dir);
  // A FIFO named like a grammar file: reading it would wait for a writer forever.
  REQUIRE(::mkfifo((dir / "pipe.grm").c_str(), 0600) == 0);
  hostile::fs::create_symlink(dir / "loop.grm", dir / "loop.grm");
  hostile::fs::create_symlink(dir / "a", dir / "b");
  hostile::fs::create_symlink(dir / "b", dir / "a");
  replace_in(prefs, "IMPORT_PATHS ::==\n  .\n", "IMPORT_PATHS ::==\n  .\n  a\n");
  const hostile::Ran r = ecgc({"lint", prefs.string()});
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK(r.err.find("cannot read " + (dir / "pipe.grm").string() +
                   ": it is not a regular file [missing-file]") != std::string::npos);
  CHECK(r.err.find("cannot read " + (dir / "loop.grm").string() +
                   ": Too many levels of symbolic links [missing-file]") != std::string::npos);
  CHECK(r.err.find((dir / "a").string() +
                   " is a symbolic link that cannot be followed: Too many levels of symbolic "
                   "links [missing-file]") != std::string::npos);
  hostile::fs::remove_all(dir);
}

TEST_CASE("a build killed while writing its table leaves no temporary file", "[ecgc][hostile]") {
  const path dir = hostile::scratch("killed");
  const path prefs = path(CONSTRUE_SOURCE_DIR) / "grammars/en-robot/en-robot.prefs";
  // A file size limit below the table's size: the kernel kills ecgc (SIGXFSZ) in the middle
  // of writing it, the way an interrupted build stops.
  const hostile::Ran r = hostile::run({"prlimit", "--fsize=20000", hostile::binary("ecgc").string(),
                                       "build", prefs.string(), "-o", (dir / "en.ecgt").string()});
  CHECK(r.status == -1);  // ended by the signal
  CHECK(hostile::fs::is_empty(dir));
  hostile::fs::remove_all(dir);
}

TEST_CASE("a line over 16384 bytes is refused in every file kind, at its line and column",
          "[ecgc][hostile]") {
  // The comment syntax of each kind, so that only the length is wrong.
  const std::vector<std::pair<std::string, std::string>> kinds{
      {"tiny.prefs", "// "},   {"tiny.grm", "// "},  {"tiny.ont", "// "},     {"tiny.tokens", "# "},
      {"tiny.ecgmorph", "# "}, {"tiny.morph", "# "}, {"tiny.mappings", "// "}};
  for (const auto& [file, comment] : kinds) {
    INFO(file);
    const path dir = hostile::scratch("long_line");
    const path prefs = tiny_copy(dir);
    std::string text = hostile::slurp(dir / file);
    if (!text.empty() && text.back() != '\n') text += '\n';
    const auto line = std::count(text.begin(), text.end(), '\n') + 1;
    std::ofstream(dir / file, std::ios::binary | std::ios::trunc)
        << text << comment << std::string(20000, 'x') << "\n";
    const std::string where = (dir / file).lexically_normal().string() + ":" +
                              std::to_string(line) + ":16385: error: this line is " +
                              std::to_string(20000 + comment.size()) +
                              " bytes long; a line is at most 16384 bytes (kMaxLineBytes), so "
                              "nothing of this file is read [line-too-long]";
    const hostile::Ran lint = ecgc({"lint", prefs.string()});
    CHECK(lint.status == 1);
    CHECK(lint.err.find(where) != std::string::npos);
    const hostile::Ran build = ecgc({"build", prefs.string(), "-o", (dir / "t.ecgt").string()});
    CHECK(build.status == 1);
    CHECK_FALSE(hostile::fs::exists(dir / "t.ecgt"));
    hostile::fs::remove_all(dir);
  }
}

TEST_CASE("a line of exactly 16384 bytes is read", "[ecgc][hostile]") {
  const path dir = hostile::scratch("long_line_ok");
  const path prefs = tiny_copy(dir);
  append(dir / "tiny.grm", "\n// " + std::string(16384 - 3, 'x') + "\n");
  const hostile::Ran lint = ecgc({"lint", prefs.string()});
  CHECK(lint.status == 0);
  CHECK(lint.err.find("line-too-long") == std::string::npos);
  hostile::fs::remove_all(dir);
}
