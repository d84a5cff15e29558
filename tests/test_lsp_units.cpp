// The pieces of the language server in process: positions and URIs, message framing,
// suppression comments, re-parsing one file of a project, and the symbol index.
#include <catch2/catch.hpp>
#include <sstream>

#include "ecgc/incremental.hpp"
#include "ecgc/lookup.hpp"
#include "ecgc/suppress.hpp"
#include "test_lsp_support.hpp"
#include "text.hpp"
#include "transport.hpp"
#include "workspace.hpp"

using namespace ecgc;
using lsp_test::fs::path;

TEST_CASE("lsp text: positions in UTF-16 units and in bytes", "[lsp][unit]") {
  std::string text = "ab\n\xC3\xA9x\xF0\x9F\x98\x80y\r\nlast";  // é (2 bytes), 😀 (4 bytes)
  lsp::LineMap u16(text, lsp::Encoding::Utf16);
  lsp::LineMap u8(text, lsp::Encoding::Utf8);
  std::uint32_t y = static_cast<std::uint32_t>(text.find('y'));
  CHECK(u16.position(y).line == 1);
  CHECK(u16.position(y).character == 4);  // é x and the two units of 😀
  CHECK(u8.position(y).character == 7);
  CHECK(u16.offset({1, 4}) == y);
  CHECK(u8.offset({1, 7}) == y);
  CHECK(u16.offset({1, 99}) == text.find('\r'));  // past the line's end: its end
  CHECK(u16.offset({9, 0}) == text.size());       // past the last line: the end
  CHECK(u16.position(static_cast<std::uint32_t>(text.find("last"))).line == 2);
}

TEST_CASE("lsp text: file URIs", "[lsp][unit]") {
  CHECK(lsp::path_from_uri("file:///a%20b/c.grm") == "/a b/c.grm");
  CHECK(lsp::uri_from_path("/a b/ñ.grm") == "file:///a%20b/%C3%B1.grm");
  CHECK(lsp::path_from_uri(lsp::uri_from_path("/x y/ñ.grm")) == "/x y/ñ.grm");
  CHECK_FALSE(lsp::path_from_uri("untitled:1"));
  CHECK_FALSE(lsp::path_from_uri("file:///bad%2"));
  CHECK_FALSE(lsp::path_from_uri("file:///nul%00byte"));
  CHECK_FALSE(lsp::path_from_uri("file://host/share/a.grm"));
}

TEST_CASE("lsp transport: framing, resynchronisation and limits", "[lsp][unit]") {
  using Status = lsp::Incoming::Status;
  std::istringstream in(
      "Content-Length: 2\r\nContent-Type: utf-8\r\n\r\n{}"
      "noise\r\nx{}Content-Length: 4\r\n\r\n[1,2]"
      "Content-Length: 99\r\n\r\n" +
      std::string(99, 'z') + "Content-Length: 50\r\n\r\nshort");
  lsp::Incoming a = lsp::read_message(in, 64);
  CHECK(a.status == Status::Message);
  CHECK(a.body == "{}");
  lsp::Incoming b = lsp::read_message(in, 64);
  CHECK(b.status == Status::Message);
  CHECK(b.body == "[1,2");
  CHECK_FALSE(b.problem.empty());  // the noise line
  lsp::Incoming c = lsp::read_message(in, 64);
  CHECK(c.status == Status::Skipped);  // "]" then a header found inside that garbage line
  lsp::Incoming d = lsp::read_message(in, 64);
  CHECK(d.status == Status::End);
  CHECK(d.problem.find("ended inside a message") != std::string::npos);
}

TEST_CASE("lsp transport: nesting depth is measured outside strings", "[lsp][unit]") {
  CHECK_FALSE(lsp::nests_deeper_than("[[1]]", 2));
  CHECK(lsp::nests_deeper_than("[[[1]]]", 2));
  CHECK(lsp::nests_deeper_than(R"({"a":{"b":[1]}})", 2));
  CHECK_FALSE(lsp::nests_deeper_than(R"(["[[[[", "\"[[[["])", 1));
}

TEST_CASE("suppression comments silence the named checks", "[lsp][unit]") {
  CHECK(ignored_checks("x // ecgc-ignore: a-b, c") == std::vector<std::string>{"a-b", "c"});
  CHECK(ignored_checks("# ecgc-ignore unused-construction") ==
        std::vector<std::string>{"unused-construction"});
  CHECK(ignored_checks("ecgc-ignore: a").empty());  // not in a comment
  SourceManager sources;
  FileId f = sources.add("a.grm",
                         "schema A // ecgc-ignore: undefined-type\n"
                         "// ecgc-ignore: duplicate-definition\n"
                         "schema B\n"
                         "schema C\n");
  Diagnostics diags;
  diags.report("undefined-type", Span{f, 0, 6}, "silenced on its line");
  diags.report("duplicate-definition", Span{f, 0, 6}, "not this line's comment");
  diags.report("duplicate-definition", Span{f, 77, 83}, "silenced by the line above");
  diags.report("duplicate-definition", Span{f, 86, 92}, "two lines below: kept");
  apply_suppressions(diags, sources);
  std::vector<std::string> kept;
  for (const Diagnostic& d : diags.items())
    kept.push_back(d.message);
  CHECK(kept == std::vector<std::string>{"not this line's comment", "two lines below: kept"});
}

TEST_CASE("reparse_file: one file again, its package carried to the next", "[lsp][unit]") {
  lsp_test::fs::path dir =
      lsp_test::fs::temp_directory_path() / ("construe-reparse-" + std::to_string(getpid()));
  lsp_test::fs::create_directories(dir / "g");
  std::ofstream(dir / "g/a.grm") << "package one\nschema A\n";
  std::ofstream(dir / "g/b.grm") << "schema B\n  subcase of A\n";
  std::ofstream(dir / "p.prefs")
      << "PACKAGE_NAME ::==\n  one\n  two\n;\nIMPORT_PATHS ::==\n  g\n;\n"
         "TABLE_PATH = t.morph\n";
  std::ofstream(dir / "t.morph") << "Constructional\nMeaning\n";
  Diagnostics load;
  std::optional<Project> p = load_project((dir / "p.prefs").string(), load);
  REQUIRE(p);
  FileId a = p->groups.at(0).files.at(0).file;
  FileId b = p->groups.at(0).files.at(1).file;
  CHECK(p->groups[0].files[1].definitions.at(0).package == "one");
  REQUIRE(reparse_file(*p, a, "package two\nschema A\nschema A2 ((\n", load) == Reparse::Done);
  CHECK(p->groups[0].files[0].definitions.size() >= 2);
  CHECK(p->groups[0].files[1].definitions.at(0).package == "two");  // b.grm parsed again
  CHECK(p->sources.text(b) == "schema B\n  subcase of A\n");
  bool syntax_error = false;
  for (const Diagnostic& d : load.items())
    syntax_error = syntax_error || d.span.file == a;
  CHECK(syntax_error);
  REQUIRE(reparse_file(*p, a, "package two\nschema A\n", load) == Reparse::Done);
  for (const Diagnostic& d : load.items())
    CHECK_FALSE(d.span.file == a);  // the old file's syntax error is gone with it
  CHECK(reparse_file(*p, p->prefs->file, "", load) == Reparse::NeedsReload);
  CHECK(reparse_file(*p, FileId{999}, "", load) == Reparse::NotInProject);
  lsp_test::fs::remove_all(dir);
}

TEST_CASE("symbol index: roles through inheritance and chains", "[lsp][unit]") {
  lsp_test::fs::path dir =
      lsp_test::fs::temp_directory_path() / ("construe-lookup-" + std::to_string(getpid()));
  lsp_test::fs::create_directories(dir);
  std::string text =
      "schema Base\n"
      "  roles\n"
      "    colour\n"
      "schema Thing\n"
      "  subcase of Base\n"
      "construction Word\n"
      "  meaning: Thing\n"
      "  constraints\n"
      "    self.m.colour <-- \"red\"\n";
  std::ofstream(dir / "x.grm") << text;
  auto project = lsp::load_file_project((dir / "x.grm").string());
  lsp_test::fs::remove_all(dir);
  REQUIRE(project);
  FileId f = project->file(lsp::normal_path((dir / "x.grm").string()));
  REQUIRE(f.valid());
  auto use = static_cast<std::uint32_t>(text.find("colour <--") + 2);
  const Occurrence* o = occurrence_at(project->symbols, f, use);
  REQUIRE(o);
  CHECK(o->kind == SymbolKind::Role);
  CHECK(o->declaration.begin == text.find("colour"));  // declared in Base, used via Thing
  CHECK(project->grammar.name(*o->owner) == "Thing");
  CHECK(references_to(project->symbols, *o).size() == 2);
  const Occurrence* parent =
      occurrence_at(project->symbols, f, static_cast<std::uint32_t>(text.find("of Base") + 3));
  REQUIRE(parent);
  CHECK(parent->kind == SymbolKind::Type);
  CHECK(parent->declaration.begin == text.find("Base"));
  auto def = definition_at(project->project, project->grammar, f, use);
  REQUIRE(def);
  CHECK(project->grammar.name(*def) == "Word");
}
