// The .prefs reader and its quirks (ecg-language.md section 8.1).
#include <catch2/catch.hpp>

#include "ecgc/parse.hpp"
#include "test_ecgc_files_support.hpp"

using files_test::add;
using files_test::Parsed;
using files_test::summary;
using files_test::TempDir;
using Strings = std::vector<std::string>;

namespace {

ecgc::ast::Prefs prefs(Parsed& p, std::string text, std::string path = "test.prefs") {
  add(p, std::move(text), std::move(path));
  return ecgc::parse_prefs(p.file, p.sources, p.diags);
}

Strings items(const ecgc::ast::Prefs& prefs, std::string_view key) {
  Strings out;
  if (const auto* list = prefs.list(key)) {
    for (const auto& item : *list)
      out.push_back(item.text);
  }
  return out;
}

std::string value(const ecgc::ast::Prefs& prefs, std::string_view key) {
  const auto* s = prefs.setting(key);
  return s ? s->value : "<unset>";
}

ecgc::LineCol where(const Parsed& p, const ecgc::Span& s) {
  return p.sources.line_col(s);
}

}  // namespace

TEST_CASE("prefs: the example of section 8.1", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "// kitchen.prefs\r\n"
                  "GRAMMAR_EXTENSIONS = grm\r\n"
                  "PACKAGE_NAME ::==\r\n"
                  "  kitchen\r\n"
                  ";\r\n"
                  "IMPORT_PATHS ::==\r\n"
                  "\t./kitchen\r\n"
                  "  ./more words\r\n"
                  ";\r\n"
                  "TABLE_PATH = ./kitchen/kitchen.morph\r\n"
                  "ROBUST = FALSE\r\n"
                  "BEAM_SIZE = 20\r\n"
                  "MULTI_ROOT_PENALTY = -3\r\n"
                  "EXAMPLE_SENTENCES ::==\r\n"
                  "  put the red mug on the table\r\n"
                  "\r\n"
                  ";\r\n");
  CHECK(summary(p).empty());
  CHECK(items(pr, "PACKAGE_NAME") == Strings{"kitchen"});
  CHECK(items(pr, "IMPORT_PATHS") == Strings{"./kitchen", "./more words"});
  CHECK(items(pr, "EXAMPLE_SENTENCES") == Strings{"put the red mug on the table"});
  CHECK(value(pr, "GRAMMAR_EXTENSIONS") == "grm");
  CHECK(value(pr, "BEAM_SIZE") == "20");
  CHECK(pr.settings.size() == 5);
  const auto* beam = pr.setting("BEAM_SIZE");
  CHECK(where(p, beam->span).line == 12);
  CHECK(where(p, beam->value_span).column == 13);
  CHECK(where(p, pr.list("IMPORT_PATHS")->at(0).span).column == 2);
  CHECK(pr.base_dir == ".");
}

TEST_CASE("prefs: quotes are deleted and a value ends at a second '='", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "TABLE_PATH = \"./a b.morph\"\n"
                  "MAPPING_PATH = x.mappings = y\n"
                  "PACKAGE_NAME ::==\n"
                  "\"quoted\"\n"
                  ";\n");
  CHECK(summary(p) == Strings{"ignored-prefs-line 2"});
  CHECK(value(pr, "TABLE_PATH") == "./a b.morph");
  CHECK(value(pr, "MAPPING_PATH") == "x.mappings");
  CHECK(items(pr, "PACKAGE_NAME") == Strings{"quoted"});
  CHECK(where(p, p.diags.items()[0].span).column == 27);  // the second '='
}

TEST_CASE("prefs: what works as a comment is silent", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "//DEBUG = TRUE\n"
                  "// ANALYZE_IN_CONTEXT = TRUE\n"
                  "// a plain comment line\n"
                  "//GRAMMAR_PARAMS_PATHS ::==\n"
                  "//\t./core/test.sem\n"
                  "//;\n"
                  "DEBUG = FALSE\n");
  CHECK(summary(p).empty());
  CHECK(value(pr, "DEBUG") == "FALSE");
  REQUIRE(pr.ignored_blocks.size() == 1);
  CHECK(pr.ignored_blocks[0].text == "//GRAMMAR_PARAMS_PATHS");
  CHECK(pr.list("GRAMMAR_PARAMS_PATHS") == nullptr);
}

TEST_CASE("prefs: KEY = VALUE is a setting even inside a block", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "EXAMPLE_SENTENCES ::==\n"
                  "the box = red\n"  // 2: lost from the list
                  "BEAM_SIZE = 7\n"  // 3: takes effect, but is not an item
                  "move north\n"
                  ";\n"
                  "//OLD ::==\n"
                  "ROBUST = TRUE\n"  // 7: takes effect inside the "commented" block
                  "//;\n");
  CHECK(summary(p) ==
        Strings{"ignored-prefs-line 2", "ignored-prefs-line 3", "ignored-prefs-line 7"});
  CHECK(items(pr, "EXAMPLE_SENTENCES") == Strings{"move north"});
  CHECK(value(pr, "BEAM_SIZE") == "7");
  CHECK(value(pr, "ROBUST") == "TRUE");
  CHECK(pr.setting("the box") == nullptr);
}

TEST_CASE("prefs: a sentence with ';' closes its block", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "EXAMPLE_SENTENCES ::==\n"
                  "first one\n"
                  "stop; then go\n"  // 3: closes the block
                  "second one\n"     // 4: now outside any block
                  ";\n");            // 5: no block open any more
  CHECK(summary(p) == Strings{"ignored-prefs-line 3", "ignored-prefs-line 4", "prefs-syntax 5"});
  CHECK(items(pr, "EXAMPLE_SENTENCES") == Strings{"first one"});
}

TEST_CASE("prefs: a sentence with 'include' is an include", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "EXAMPLE_SENTENCES ::==\n"
                  "please include the box\n"
                  "include\n"
                  ";\n");
  CHECK(summary(p) == Strings{"ignored-prefs-line 2", "missing-file 2", "prefs-syntax 3"});
  CHECK(items(pr, "EXAMPLE_SENTENCES").empty());
  // The path is the second word, here "include" itself.
  CHECK(where(p, p.diags.items()[1].span).column == 8);
}

TEST_CASE("prefs: block structure errors", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  ";\n"                  // 1: nothing open
                  "IMPORT_PATHS ::==\n"  // 2
                  "./a\n"
                  "ONTOLOGY_PATHS ::== ./x.ont\n"  // 4: inside a block, and text after ::==
                  "./b.ont\n"
                  "./c.ont ;\n"        // 6: closes; './c.ont' is lost
                  "TOKEN_PATH ::==\n"  // 7: never closed
                  "./t.tokens\n");
  CHECK(summary(p) == Strings{"prefs-syntax 1", "prefs-syntax 4", "ignored-prefs-line 4",
                              "ignored-prefs-line 6", "prefs-syntax 7"});
  CHECK(items(pr, "IMPORT_PATHS") == Strings{"./a"});
  CHECK(items(pr, "ONTOLOGY_PATHS") == Strings{"./b.ont"});
  CHECK(items(pr, "TOKEN_PATH") == Strings{"./t.tokens"});
  const auto& nested = p.diags.items()[1];
  REQUIRE(nested.notes.size() == 1);
  CHECK(where(p, nested.notes[0].span).line == 2);
}

TEST_CASE("prefs: repeated settings and lists", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "BEAM_SIZE = 40\n"
                  "PACKAGE_NAME ::==\n"
                  "a\n"
                  ";\n"
                  "BEAM_SIZE = 10\n"
                  "PACKAGE_NAME ::==\n"
                  "b\n"
                  ";\n");
  CHECK(summary(p) == Strings{"prefs-repeated-setting 5", "prefs-repeated-setting 6"});
  CHECK(value(pr, "BEAM_SIZE") == "10");
  CHECK(items(pr, "PACKAGE_NAME") == Strings{"a", "b"});
  const auto& d = p.diags.items()[0];
  CHECK(d.message.find("'10', after '40'") != std::string::npos);
  REQUIRE(d.notes.size() == 1);
  CHECK(where(p, d.notes[0].span).line == 1);
}

TEST_CASE("prefs: lines with no effect", "[files][prefs]") {
  Parsed p;
  auto pr = prefs(p,
                  "IMPORT_PATHS = ./core\n"  // 1: a list written as a setting
                  "TABLE_PATH ::==\n"        // 2: a setting written as a list
                  "./x.morph\n"
                  ";\n"
                  "BEAM_SZE = 10\n"   // 5: unknown setting
                  "SENTENCES ::==\n"  // 6: unknown list
                  "hello\n"
                  ";\n"
                  "stray words\n"  // 9: neither setting nor block
                  "IMPORT_PATHS ::==\n"
                  "//./research\n"  // 11: no comments: this is an item
                  ";\n");
  CHECK(summary(p) == Strings{"ignored-prefs-line 1", "ignored-prefs-line 2",
                              "ignored-prefs-line 5", "ignored-prefs-line 6",
                              "ignored-prefs-line 9", "ignored-prefs-line 11"});
  CHECK(items(pr, "IMPORT_PATHS") == Strings{"//./research"});
  CHECK(pr.setting("TABLE_PATH") == nullptr);
  CHECK(pr.setting("IMPORT_PATHS") == nullptr);
}

TEST_CASE("prefs: includes, nested and relative to the including file", "[files][prefs]") {
  TempDir dir;
  std::string top = dir.write("top.prefs",
                              "BEAM_SIZE = 5\n"
                              "include sub/one.prefs\n"
                              "IMPORT_PATHS ::==\n"
                              "./top-grammar\n"
                              ";\n");
  dir.write("sub/one.prefs",
            "include two.prefs\n"
            "IMPORT_PATHS ::==\n"
            "./one-grammar\n"
            ";\n");
  dir.write("sub/two.prefs", "ROBUST = TRUE\nBEAM_SIZE = 6\n");
  Parsed p;
  std::string text;
  REQUIRE(ecgc::read_file(top, text));
  auto pr = prefs(p, text, top);
  // The included file gave IMPORT_PATHS first; the second block adds to it.
  CHECK(summary(p) == Strings{"prefs-repeated-setting two.prefs:2", "prefs-repeated-setting 3"});
  REQUIRE(pr.included_files.size() == 2);
  CHECK(p.sources.path(pr.included_files[1]).ends_with("sub/two.prefs"));
  CHECK(value(pr, "ROBUST") == "TRUE");
  CHECK(value(pr, "BEAM_SIZE") == "6");
  const auto* imports = pr.list("IMPORT_PATHS");
  REQUIRE(imports->size() == 2);
  CHECK(imports->at(0).text == "./one-grammar");
  CHECK(imports->at(0).span.file == pr.included_files[0]);  // resolved against sub/
  CHECK(imports->at(1).span.file == p.file);
}

TEST_CASE("prefs: include problems", "[files][prefs]") {
  TempDir dir;
  std::string a = dir.write("a.prefs", "include b.prefs\n//include this\ninclude\n");
  dir.write("b.prefs", "include a.prefs\ninclude missing.prefs extra\n");
  Parsed p;
  std::string text;
  REQUIRE(ecgc::read_file(a, text));
  prefs(p, text, a);
  CHECK(summary(p) == Strings{"ignored-prefs-line 2", "missing-file 2", "prefs-syntax 3",
                              "prefs-syntax b.prefs:1", "missing-file b.prefs:2",
                              "ignored-prefs-line b.prefs:2"});
}

TEST_CASE("prefs: BASE sets the folder relative paths resolve against", "[files][prefs]") {
  Parsed plain;
  CHECK(prefs(plain, "", "/some/dir/x.prefs").base_dir == "/some/dir");
  Parsed based;
  CHECK(prefs(based, "BASE = ../other\n", "/some/dir/x.prefs").base_dir == "/some/other");
  Parsed absolute;
  CHECK(prefs(absolute, "BASE = /abs\n", "/some/dir/x.prefs").base_dir == "/abs");
}
