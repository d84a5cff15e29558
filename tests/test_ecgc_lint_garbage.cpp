// Garbage in: binary bytes, an empty file, 10 MB lines, 100,000 truncated or deeply nested
// definitions, a real definition cut at every byte. ecgc must answer each with diagnostics
// (or none, where the input is fine) and return, quickly: no crash, no hang, also under
// ASan/UBSan (CONSTRUE_SANITIZE=ON builds run the same tests).
#include <catch2/catch.hpp>
#include <chrono>
#include <random>

#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/parse.hpp"
#include "test_ecgc_lint_support.hpp"

using namespace lint_test;

namespace {

struct Outcome {
  std::size_t errors = 0, warnings = 0;
  Strings summary;
  double seconds = 0;
};

// Parses and resolves `text` as one grammar file, as `ecgc check-file` does.
Outcome check_text(std::string text) {
  auto t0 = std::chrono::steady_clock::now();
  ecgc::Diagnostics diags;
  ecgc::Project project;
  ecgc::FileId file = project.sources.add("garbage.grm", std::move(text));
  ecgc::ImportGroup group;
  group.path = "garbage.grm";
  std::string package = "global";
  group.files.push_back(ecgc::parse_grammar(file, project.sources, diags, package));
  project.groups.push_back(std::move(group));
  ecgc::Grammar g = ecgc::resolve(project, diags);
  Outcome out;
  out.errors = diags.error_count();
  out.warnings = diags.warning_count();
  out.summary = summary(diags, project.sources, fs::current_path());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

bool has(const Outcome& o, const std::string& check) {
  return std::any_of(o.summary.begin(), o.summary.end(),
                     [&](const std::string& s) { return check_of(s) == check; });
}

// Generous: a Release build takes a fraction of this; sanitizers make it several times slower.
constexpr double kSeconds = 60;

std::string repeat(const std::string& piece, std::size_t times) {
  std::string s;
  s.reserve(piece.size() * times);
  for (std::size_t i = 0; i < times; ++i)
    s += piece;
  return s;
}

}  // namespace

TEST_CASE("garbage: random binary bytes", "[lint][garbage]") {
  std::mt19937 random(2024);
  std::string bytes(64 * 1024, '\0');
  for (char& c : bytes)
    c = static_cast<char>(random() & 0xff);
  Outcome o = check_text(bytes);
  CHECK(o.errors > 0);
  // Bounded output: the lexer and the parser each stop reporting after a limit per file.
  CHECK(o.summary.size() <= 200);
  CHECK(o.seconds < kSeconds);
}

TEST_CASE("garbage: NUL bytes and control characters", "[lint][garbage]") {
  Outcome o = check_text(std::string(100000, '\0'));
  CHECK(has(o, "unknown-character"));
  CHECK(o.summary.size() <= 60);
}

TEST_CASE("garbage: an empty file and one of blanks only are fine", "[lint][garbage]") {
  CHECK(check_text("").summary.empty());
  CHECK(check_text(std::string(100000, '\n') + "  \t \r\n").summary.empty());
}

TEST_CASE("garbage: 10 MB lines", "[lint][garbage]") {
  constexpr std::size_t kTen = 10 * 1024 * 1024;
  SECTION("one identifier") {
    Outcome o = check_text("package lint\n" + std::string(kTen, 'a') + "\n");
    CHECK(o.summary == Strings{"unexpected-token garbage.grm:2"});
    CHECK(o.seconds < kSeconds);
  }
  SECTION("a string never closed") {
    Outcome o = check_text("package lint\nschema S roles x constraints x <-- \"" +
                           std::string(kTen, 's') + "\n");
    CHECK(o.summary == Strings{"unterminated-string garbage.grm:2"});
  }
  SECTION("a slot chain of five million steps") {
    Outcome o = check_text("package lint\nschema S roles x constraints x." +
                           repeat("y.", kTen / 2) + "y <-- \"1\"\n");
    CHECK(o.summary == Strings{"bad-slot-chain garbage.grm:2"});
    CHECK(o.seconds < kSeconds);
  }
  SECTION("ten million unknown characters") {
    Outcome o = check_text("package lint\nschema S roles x " + std::string(kTen, ';') + "\n");
    CHECK(has(o, "unknown-character"));
    CHECK(o.summary.size() <= 60);
    CHECK(o.seconds < kSeconds);
  }
  SECTION("100,000 roles in one schema, and a subcase inheriting them") {
    std::string roles;
    for (int i = 0; i < 100000; ++i)
      roles += " r" + std::to_string(i % 99999);
    Outcome o = check_text("package lint\nschema S roles" + roles + "\nschema T subcase of S\n");
    CHECK(o.summary == Strings{"duplicate-definition garbage.grm:2"});
    CHECK(o.seconds < kSeconds);
  }
}

TEST_CASE("garbage: 100,000 definitions", "[lint][garbage]") {
  constexpr int kMany = 100000;
  SECTION("each truncated after 'subcase of'") {
    std::string text;
    for (int i = 0; i < kMany; ++i)
      text += "construction C" + std::to_string(i) + " subcase of\n";
    Outcome o = check_text(text);
    CHECK(has(o, "keyword-as-identifier"));  // `subcase of construction`
    CHECK(has(o, "too-many-definitions"));
    CHECK(o.summary.size() < 200);
    CHECK(o.seconds < kSeconds);
  }
  SECTION("nested 100,000 deep: each a subcase of the next") {
    std::string text = "package lint\n";
    for (int i = 0; i < kMany; ++i) {
      text += "general construction C" + std::to_string(i) + " subcase of C" +
              std::to_string(i + 1) + "\n";
    }
    Outcome o = check_text(text);
    CHECK(o.errors == 2);  // too-many-definitions, and C16383's parent is one of those left out
    CHECK(has(o, "too-many-definitions"));
    CHECK(o.seconds < kSeconds);
  }
  SECTION("a cycle through 16,000 schemas, with a long chain below it") {
    std::string text = "package lint\n";
    for (int i = 0; i < 8000; ++i) {
      text +=
          "schema S" + std::to_string(i) + " subcase of S" + std::to_string((i + 1) % 8000) + "\n";
    }
    for (int i = 0; i < 8000; ++i) {
      text += "schema T" + std::to_string(i) + " subcase of " +
              (i + 1 < 8000 ? "T" + std::to_string(i + 1) : std::string("S0")) + "\n";
    }
    Outcome o = check_text(text);
    CHECK(o.summary == Strings{"subcase-cycle garbage.grm:2"});
    CHECK(o.seconds < kSeconds);
  }
  SECTION("100,000 comments opened and never closed") {
    Outcome o = check_text(repeat("/* ", kMany) + "\nschema S\n");
    CHECK(has(o, "comment-swallows-definitions"));
    CHECK(o.summary.size() <= 60);
    CHECK(o.seconds < kSeconds);
  }
  SECTION("100,000 annotation brackets") {
    Outcome o = check_text(
        "package lint\ngeneral construction W\nconstruction P\n"
        "  constructional constituents a: W " +
        repeat("[", kMany) + "\n");
    CHECK(o.summary == Strings{"unexpected-token garbage.grm:4"});
  }
}

TEST_CASE("garbage: a real definition cut at every byte", "[lint][garbage]") {
  // The base grammar of the project corpus: schemas, general and concrete constructions,
  // every block kind, @types, strings and a ROOT.
  std::string full = slurp(kLintDir / "projects/base/grammar/base.grm");
  REQUIRE(full.size() > 500);
  CHECK(check_text(full).errors == 0);
  std::size_t with_errors = 0;
  for (std::size_t n = 0; n < full.size(); ++n) {
    Outcome o = check_text(full.substr(0, n));
    with_errors += o.errors > 0 ? 1 : 0;
    // A cut leaves at most a few independent problems, never a flood.
    INFO("cut after " << n << " bytes");
    CHECK(o.summary.size() <= 8);
  }
  // Most cuts end inside a definition and are errors (a cut between definitions is fine).
  CHECK(with_errors > full.size() / 4);
}

TEST_CASE("garbage: ancestors through a cycle are those of its members and above", "[lint]") {
  ecgc::Diagnostics diags;
  ecgc::Project project;
  ecgc::FileId file = project.sources.add("cycle.grm",
                                          "schema Top\n"
                                          "schema A subcase of B, Top\n"
                                          "schema B subcase of C\n"
                                          "schema C subcase of A\n"
                                          "schema Below subcase of B\n"
                                          "schema Aside\n");
  ecgc::ImportGroup group;
  std::string package = "global";
  group.files.push_back(ecgc::parse_grammar(file, project.sources, diags, package));
  project.groups.push_back(std::move(group));
  ecgc::Grammar g = ecgc::resolve(project, diags);
  auto type = [&](const char* name) { return *g.find(ecgc::Lattice::Schema, name); };
  for (const char* member : {"A", "B", "C"}) {
    INFO(member);
    for (const char* above : {"A", "B", "C", "Top"})
      CHECK(g.subtype(type(member), type(above)));
    CHECK(!g.subtype(type(member), type("Below")));
    CHECK(!g.subtype(type(member), type("Aside")));
  }
  for (const char* above : {"A", "B", "C", "Top", "Below"})
    CHECK(g.subtype(type("Below"), type(above)));
  CHECK(!g.subtype(type("Top"), type("A")));
  CHECK(diags.error_count() == 1);  // the cycle, once
}
