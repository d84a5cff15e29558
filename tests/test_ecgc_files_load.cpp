// load_project and load_single_file on small projects written to a temporary folder.
#include <algorithm>

#include <catch2/catch.hpp>

#include "ecgc/load.hpp"
#include "test_ecgc_files_support.hpp"

using files_test::summary;
using files_test::TempDir;
using Strings = std::vector<std::string>;

namespace {

const char* const kTable =
    "Constructional\nSingular :: , :: Noun\nMeaning\nSingular :: , :: Noun\n";

// A project with every file kind; `prefs_tail` is appended to the prefs file.
std::string write_project(const TempDir& dir, const std::string& prefs_tail = "") {
  dir.write("g/b.grm", "package second\nschema B\n");
  dir.write("g/a.grm", "package first\nschema A\n");
  dir.write("g/c.grm", "schema C\n");  // no package: carries `second` over from b.grm
  dir.write("g/B.grm", "package upper\nschema Upper\n");
  dir.write("g/sub/x.grm", "schema X\n");
  dir.write("g/sub/deeper/y.grm", "schema Y\n");
  dir.write("g/a-sub/z.grm", "schema Z\n");
  dir.write("g/notes.txt", "not a grammar file\n");
  dir.write("h/only.grm", "schema H\n");
  dir.write("o/one.ont", "DEFS:\n(type thing)\n(type cup sub thing)\nINSTS:\n");
  dir.write("o/two.ont", "DEFS:\n(type mug sub cup)\nINSTS:\n");
  dir.write("o/three.def", "DEFS:\n(type ignored)\nINSTS:\n");
  dir.write("t/a.tokens", "cup :: Noun :: self.m <-- @cup\n");
  dir.write("m/a.ecgmorph", "cup cup Singular\ncups cup Plural\n");
  dir.write("m/table.morph", kTable);
  dir.write("m/a.mappings", "@cup :: $cup$\n");
  return dir.write("p.prefs",
                   "IMPORT_PATHS ::==\n"
                   "./g\n"
                   "./h/\n"
                   ";\n"
                   "ONTOLOGY_PATHS ::==\n"
                   "./o\n"
                   ";\n"
                   "TOKEN_PATH ::==\n"
                   "./t/a.tokens\n"
                   ";\n"
                   "MORPHOLOGY_PATH ::==\n"
                   "./m/a.ecgmorph\n"
                   ";\n"
                   "TABLE_PATH = ./m/table.morph\n"
                   "MAPPING_PATH = ./m/a.mappings\n"
                   "PACKAGE_NAME ::==\n"
                   "first\n"
                   "  second\n"
                   ";\n"
                   "EXAMPLE_SENTENCES ::==\n"
                   "the cup\n"
                   ";\n" +
                       prefs_tail);
}

Strings file_names(const ecgc::Project& p, const ecgc::ImportGroup& g) {
  Strings out;
  for (const auto& f : g.files) {
    std::string path(p.sources.path(f.file));
    out.push_back(path.substr(path.find("/g/") == std::string::npos ? path.rfind('/') + 1
                                                                    : path.find("/g/") + 3));
  }
  return out;
}

std::string package_of(const ecgc::ImportGroup& g, std::size_t file) {
  return g.files.at(file).definitions.at(0).package;
}

}  // namespace

TEST_CASE("load: every file kind, in a fixed order", "[files][load]") {
  TempDir dir;
  std::string prefs = write_project(dir);
  ecgc::Diagnostics diags;
  auto project = ecgc::load_project(prefs, diags);
  REQUIRE(project);
  CHECK(summary(diags, project->sources) ==
        Strings{"ignored-ontology-file 6"});  // three.def: several files, only .ont are read
  REQUIRE(project->groups.size() == 2);
  const auto& g = project->groups[0];
  // Files sorted by name byte-wise (upper case first), then subfolders sorted by name.
  CHECK(file_names(*project, g) == Strings{"B.grm", "a.grm", "b.grm", "c.grm", "a-sub/z.grm",
                                           "sub/x.grm", "sub/deeper/y.grm"});
  CHECK(package_of(g, 0) == "upper");
  CHECK(package_of(g, 3) == "second");  // c.grm has no package statement
  CHECK(package_of(g, 6) == "second");  // carried over to the end of the group
  // Each group starts again with "global".
  CHECK(package_of(project->groups[1], 0) == "global");
  CHECK(project->sources.line_col(g.prefs_span).line == 2);

  REQUIRE(project->ontologies.size() == 2);
  CHECK(project->ontologies[0].combined);
  CHECK(project->ontologies[0].types.size() == 2);
  CHECK(project->ontologies[1].types.size() == 1);
  REQUIRE(project->tokens.size() == 1);
  CHECK(project->tokens[0].entries.size() == 1);
  REQUIRE(project->morphologies.size() == 1);
  CHECK(project->morphologies[0].forms.size() == 2);
  REQUIRE(project->inflections);
  CHECK(project->inflections->entries.size() == 2);
  REQUIRE(project->mappings);
  CHECK(project->mappings->mappings.size() == 1);
  CHECK(project->package_names == Strings{"first", "second"});
  REQUIRE(project->package_name_spans.size() == 2);
  CHECK(project->sources.line_col(project->package_name_spans[1]).line == 18);
  CHECK(project->sources.line_col(project->package_name_spans[1]).column == 3);
  CHECK(project->example_sentences == Strings{"the cup"});
  CHECK(project->base_dir == dir.path().string());
}

TEST_CASE("load: the order does not depend on the order files were created", "[files][load]") {
  TempDir one, two;
  for (const char* name : {"z.grm", "m.grm", "a.grm", "k/q.grm", "b/q.grm"}) {
    one.write(std::string("g/") + name, "schema S\n");
  }
  for (const char* name : {"b/q.grm", "a.grm", "k/q.grm", "z.grm", "m.grm"}) {
    two.write(std::string("g/") + name, "schema S\n");
  }
  std::string tail = "IMPORT_PATHS ::==\n./g\n;\nTABLE_PATH = t.morph\n";
  one.write("t.morph", kTable);
  two.write("t.morph", kTable);
  ecgc::Diagnostics d1, d2;
  auto p1 = ecgc::load_project(one.write("p.prefs", tail), d1);
  auto p2 = ecgc::load_project(two.write("p.prefs", tail), d2);
  REQUIRE(p1);
  REQUIRE(p2);
  CHECK(file_names(*p1, p1->groups[0]) == file_names(*p2, p2->groups[0]));
  CHECK(file_names(*p1, p1->groups[0]) == Strings{"a.grm", "m.grm", "z.grm", "b/q.grm", "k/q.grm"});
}

TEST_CASE("load: one ontology file is read as it is, whatever its extension", "[files][load]") {
  TempDir dir;
  dir.write("only.def", "DEFS:\n(type a)\nINSTS:\n");
  dir.write("t.morph", kTable);
  ecgc::Diagnostics diags;
  auto project =
      ecgc::load_project(dir.write("p.prefs",
                                   "ONTOLOGY_PATHS ::==\nonly.def\n;\nTABLE_PATH = t.morph\n"
                                   "IMPORT_PATHS ::==\n.\n;\n"),
                         diags);
  REQUIRE(project);
  CHECK(summary(diags, project->sources) == Strings{"empty-import-path 6"});
  REQUIRE(project->ontologies.size() == 1);
  CHECK_FALSE(project->ontologies[0].combined);
  CHECK(project->ontologies[0].types.size() == 1);
}

TEST_CASE("load: grammar extensions are plain suffixes", "[files][load]") {
  TempDir dir;
  dir.write("g/a.cxn", "schema A\n");
  dir.write("g/b.program", "schema B\n");  // ends with "grm"? no: with "ram"
  dir.write("g/c.xgrm", "schema C\n");     // ends with "grm": a grammar file
  dir.write("g/d.txt", "not one\n");
  dir.write("t.morph", kTable);
  ecgc::Diagnostics diags;
  auto project =
      ecgc::load_project(dir.write("p.prefs",
                                   "GRAMMAR_EXTENSIONS = grm cxn\nIMPORT_PATHS ::==\n./g\n;\n"
                                   "TABLE_PATH = t.morph\n"),
                         diags);
  REQUIRE(project);
  CHECK(summary(diags, project->sources).empty());
  CHECK(file_names(*project, project->groups[0]) == Strings{"a.cxn", "c.xgrm"});
}

TEST_CASE("load: missing files are reported at the prefs line naming them", "[files][load]") {
  TempDir dir;
  dir.write("folder/x.tokens", "");
  ecgc::Diagnostics diags;
  auto project = ecgc::load_project(dir.write("p.prefs",
                                              "IMPORT_PATHS ::==\n"
                                              "./nowhere\n"      // 2
                                              "//./commented\n"  // 3
                                              ";\n"
                                              "ONTOLOGY_PATHS ::==\n"
                                              "./none.ont\n"  // 6
                                              ";\n"
                                              "TOKEN_PATH ::==\n"
                                              "./folder\n"     // 9: a folder
                                              "./no.tokens\n"  // 10
                                              ";\n"
                                              "MORPHOLOGY_PATH ::==\n"
                                              "./no.ecgmorph\n"  // 13
                                              ";\n"
                                              "MAPPING_PATH = no.mappings\n"),  // 15
                                    diags);
  REQUIRE(project);
  CHECK(summary(diags, project->sources) ==
        Strings{"missing-table-path 1", "missing-file 2", "ignored-prefs-line 3", "missing-file 3",
                "missing-file 6", "prefs-bad-value 9", "missing-file 10", "missing-file 13",
                "missing-file 15"});
  CHECK(project->groups.empty());
  const auto& items = diags.items();
  auto commented = std::find_if(items.begin(), items.end(), [](const ecgc::Diagnostic& d) {
    return d.check == ecgc::CheckId::MissingFile &&
           d.message.find("no comments") != std::string::npos;
  });
  CHECK(commented != items.end());
  CHECK(project->sources.line_col(items.back().span).column == 16);  // MAPPING_PATH's value
}

TEST_CASE("load: parameters, their defaults and bad values", "[files][load]") {
  TempDir dir;
  dir.write("t.morph", kTable);
  dir.write("g/a.grm", "schema A\n");
  std::string base = "IMPORT_PATHS ::==\ng\n;\nTABLE_PATH = t.morph\n";
  SECTION("defaults") {
    ecgc::Diagnostics diags;
    auto project = ecgc::load_project(dir.write("p.prefs", base), diags);
    REQUIRE(project);
    CHECK(diags.items().empty());
    const ecgc::Parameters& p = project->parameters;
    CHECK_FALSE(p.robust);
    CHECK(p.beam_size == 3);
    CHECK(p.beam_width == 3);
    CHECK_FALSE(p.variable_beam);
    CHECK(p.num_analyses == 3);
    CHECK(p.multi_root_penalty == -10.0);
    CHECK_FALSE(p.default_omission_prob);
    CHECK_FALSE(p.analyze_in_context);
  }
  SECTION("values") {
    ecgc::Diagnostics diags;
    auto project = ecgc::load_project(
        dir.write("p.prefs", base + "ROBUST = true\nBEAM_SIZE = +40\nBEAM_WIDTH = -2\n"
                                    "VARIABLE_BEAM=TRUE\nNUM_ANALYSES_RETURNED = 4\n"
                                    "MULTI_ROOT_PENALTY = 3.5\nDEFAULT_OMISSION_PROB = .1\n"
                                    "ANALYZE_IN_CONTEXT = True\nDEBUG = FALSE\n"
                                    "FILE_ENCODING = utf-8\n"),
        diags);
    REQUIRE(project);
    CHECK(diags.items().empty());
    const ecgc::Parameters& p = project->parameters;
    CHECK(p.robust);
    CHECK(p.beam_size == 40);
    CHECK(p.beam_width == -2);
    CHECK(p.variable_beam);
    CHECK(p.num_analyses == 4);
    CHECK(p.multi_root_penalty == -3.5);  // a positive penalty is negated
    REQUIRE(p.default_omission_prob);
    CHECK(*p.default_omission_prob == Approx(0.1));
    CHECK(p.analyze_in_context);
  }
  SECTION("bad values") {
    ecgc::Diagnostics diags;
    auto project =
        ecgc::load_project(dir.write("p.prefs", base + "ROBUST = yes\n"                 // 5
                                                       "BEAM_SIZE = 1O\n"               // 6
                                                       "NUM_ANALYSES_RETURNED = 0\n"    // 7
                                                       "MULTI_ROOT_PENALTY = -3,5\n"    // 8
                                                       "DEFAULT_OMISSION_PROB = 1.5\n"  // 9
                                                       "BEAM_WIDTH = 99999999999\n"     // 10
                                                       "ONTOLOGY_TYPE = OWL\n"          // 11
                                                       "FILE_ENCODING = latin-1\n"      // 12
                                                       "GRAMMAR_EXTENSIONS =\n"),       // 13
                           diags);
    REQUIRE(project);
    Strings expected;
    for (int line = 5; line <= 13; ++line)
      expected.push_back("prefs-bad-value " + std::to_string(line));
    CHECK(summary(diags, project->sources) == expected);
    CHECK(project->sources.line_col(diags.items()[1].span).column == 13);
    CHECK(project->parameters.beam_size == 3);
    CHECK(project->parameters.multi_root_penalty == -10.0);
    CHECK(project->groups.at(0).files.size() == 1);  // the default extensions apply
  }
}

TEST_CASE("load: items of an included prefs file are relative to it", "[files][load]") {
  TempDir dir;
  dir.write("inc/grammar/a.grm", "schema A\n");
  dir.write("inc/part.prefs", "IMPORT_PATHS ::==\n./grammar\n;\n");
  dir.write("t.morph", kTable);
  ecgc::Diagnostics diags;
  auto project = ecgc::load_project(
      dir.write("p.prefs", "include inc/part.prefs\nTABLE_PATH = t.morph\n"), diags);
  REQUIRE(project);
  CHECK(diags.items().empty());
  REQUIRE(project->groups.size() == 1);
  CHECK(project->groups[0].files.size() == 1);
  CHECK(project->groups[0].path == (dir.path() / "inc/grammar").string());
}

TEST_CASE("load: no IMPORT_PATHS, an unreadable prefs file", "[files][load]") {
  TempDir dir;
  dir.write("t.morph", kTable);
  ecgc::Diagnostics diags;
  auto project = ecgc::load_project(dir.write("p.prefs", "TABLE_PATH = t.morph\n"), diags);
  REQUIRE(project);
  CHECK(summary(diags, project->sources) == Strings{"empty-import-path 1"});
  ecgc::Diagnostics none;
  CHECK_FALSE(ecgc::load_project((dir.path() / "absent.prefs").string(), none));
  CHECK_FALSE(ecgc::load_project(dir.path().string(), none));  // a folder
  CHECK(none.items().empty());
}

TEST_CASE("load: a single grammar file", "[files][load]") {
  TempDir dir;
  std::string path = dir.write("one.grm", "package p\nschema A\nschema B\n");
  ecgc::Diagnostics diags;
  auto project = ecgc::load_single_file(path, diags);
  REQUIRE(project);
  CHECK(diags.items().empty());
  CHECK_FALSE(project->prefs);
  REQUIRE(project->groups.size() == 1);
  REQUIRE(project->groups[0].files.size() == 1);
  CHECK(project->groups[0].files[0].definitions.size() == 2);
  CHECK(project->groups[0].files[0].definitions[0].package == "p");
  CHECK(project->base_dir == dir.path().string());
  CHECK_FALSE(ecgc::load_single_file((dir.path() / "none.grm").string(), diags));
}
