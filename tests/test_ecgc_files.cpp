// The .ont and .tokens readers, and garbage input for every reader.
#include <catch2/catch.hpp>

#include "ecgc/parse.hpp"
#include "test_ecgc_files_support.hpp"

using files_test::add;
using files_test::Parsed;
using files_test::summary;
using Strings = std::vector<std::string>;

namespace {

ecgc::ast::OntologyFile ontology(Parsed& p, std::string text, bool combined = false) {
  add(p, std::move(text), "test.ont");
  return ecgc::parse_ontology(p.file, p.sources, p.diags, combined);
}

ecgc::ast::TokenFile tokens(Parsed& p, std::string text) {
  add(p, std::move(text), "test.tokens");
  return ecgc::parse_tokens(p.file, p.sources, p.diags);
}

std::vector<std::string> parent_names(const ecgc::ast::OntologyType& t) {
  std::vector<std::string> out;
  for (const auto& n : t.parents)
    out.push_back(n.text);
  return out;
}

ecgc::LineCol where(const Parsed& p, const ecgc::Span& s) {
  return p.sources.line_col(s);
}

}  // namespace

// ---- .ont ----------------------------------------------------------------------------------

TEST_CASE("ontology: the layout of section 5.1", "[files][ont]") {
  Parsed p;
  auto ont = ontology(p,
                      "// kitchen.ont -- tiny ontology\n"
                      "DEFS:\n"
                      "(type thing)\n"
                      "(type vessel sub thing)\n"
                      "(type cup sub vessel)\n"
                      "(type mug sub cup furniture)  // two parents\n"
                      "(type furniture sub thing)\n"
                      "INSTS:\n");
  CHECK(summary(p).empty());
  REQUIRE(ont.types.size() == 5);
  CHECK(ont.types[0].name.text == "thing");
  CHECK(ont.types[0].parents.empty());
  CHECK(parent_names(ont.types[3]) == Strings{"cup", "furniture"});
  CHECK(where(p, ont.types[3].name.span).line == 6);
  CHECK(where(p, ont.types[3].name.span).column == 7);
  CHECK(where(p, ont.types[3].parents[1].span).column == 19);
  CHECK(p.sources.text(p.file).substr(ont.types[3].span.begin,
                                      ont.types[3].span.end - ont.types[3].span.begin) ==
        "(type mug sub cup furniture)");
  CHECK_FALSE(ont.combined);
}

TEST_CASE("ontology: every definition and instance form", "[files][ont]") {
  Parsed p;
  auto ont = ontology(p,
                      "defs:\n"
                      "(TYPE a Sub b c rel (r x) persistent (s y) (nonblocking t z) eq (r s))\n"
                      "(sub d a b)\n"
                      "(rel r a b)\n"
                      "(persistent nonblocking fun f a b)\n"
                      "(nonblocking persistent rel g a b)\n"
                      "(eq a r s)\n"
                      "(package) (import)\n"
                      "(type b) (type c) (type x) (type y) (type z)\n"
                      "Insts:\n"
                      "(ind a1 a)\n"
                      "(inst n1 a)\n"
                      "(inst a)\n"
                      "(inst i2 a p q fil (r v) fil (s \"text\"))\n"
                      "(fil r a1 \"str\")\n"
                      "(fil r a1 (inst a fil (r (inst b))))\n"
                      "(rem r a1) (rem r a1 v)\n"
                      "(setcurrentinterval i2)\n");
  CHECK(summary(p).empty());
  REQUIRE(ont.types.size() == 7);
  CHECK(parent_names(ont.types[0]) == Strings{"b", "c"});
  CHECK(ont.types[1].name.text == "d");
  CHECK(parent_names(ont.types[1]) == Strings{"a", "b"});
  CHECK(ont.relations == 3 + 1 + 4);  // three rel pairs and one eq pair; rel, fun, rel, eq
  CHECK(ont.instances == 9);
}

TEST_CASE("ontology: comments, form feeds, CR and CRLF line ends", "[files][ont]") {
  Parsed p;
  auto ont = ontology(p,
                      "/* a block comment\r\n(type hidden)\r\n*/\rDEFS:\f(type a)\r\n"
                      "// (type commented)\r(type b sub a) /* inline */ (type c sub b)\nINSTS:");
  CHECK(summary(p).empty());
  REQUIRE(ont.types.size() == 3);
  CHECK(where(p, ont.types[1].name.span).line == 6);
  CHECK(ont.types[2].name.text == "c");
}

TEST_CASE("ontology: repeated declarations are all kept in order", "[files][ont]") {
  // The resolver applies "the later one replaces the earlier" and reports conflicting parents.
  Parsed p;
  auto ont = ontology(p, "DEFS:\n(type a)\n(type b)\n(type b sub a)\n(type b sub a)\nINSTS:\n");
  CHECK(summary(p).empty());
  REQUIRE(ont.types.size() == 4);
  CHECK(ont.types[3].parents.size() == 1);
}

TEST_CASE("ontology: syntax errors point at the offending token", "[files][ont]") {
  Parsed p;
  ontology(p,
           "DEFS:\n"
           "(type sub)\n"                // 2: keyword as a name
           "type loose sub thing\n"      // 3: no parentheses
           "(type a rel (r x) sub b)\n"  // 4: clauses out of order
           "(ind a1 a)\n"                // 5: instance among definitions
           "(type ok))\n"                // 6: a ')' too many
           "(frob a)\n"                  // 7: unknown statement
           "(type 3d)\n"                 // 8: a name starting with a digit
           "(type b sub)\n"              // 9: sub without parent
           "INSTS:\n"
           "(type late)\n"             // 11: definition among instances
           "(inst a b c)\n"            // 12: three words
           "(type unclosed sub a\n");  // 13: a definition here, and never closed
  CHECK(summary(p) == Strings{"ontology-syntax 2", "ontology-syntax 3", "ontology-syntax 4",
                              "ontology-syntax 5", "ontology-syntax 6", "ontology-syntax 7",
                              "ontology-syntax 8", "ontology-syntax 9", "ontology-syntax 11",
                              "ontology-syntax 12", "ontology-syntax 13", "ontology-syntax 13"});
  const auto& d = p.diags.items();
  CHECK(where(p, d[0].span).column == 7);   // 'sub'
  CHECK(where(p, d[2].span).column == 19);  // the second 'sub'
  CHECK(where(p, d[4].span).column == 10);  // the second ')'
  CHECK(where(p, d[10].span).column == 1);  // the '(' of the unclosed statement
}

TEST_CASE("ontology: DEFS: and INSTS: are required once each, in order", "[files][ont]") {
  Parsed none;
  ontology(none, "(type a)\n");
  CHECK(summary(none) == Strings{"ontology-syntax 1", "ontology-syntax 1", "ontology-syntax 1"});
  Parsed twice;
  ontology(twice, "DEFS:\n(type a)\nDEFS:\nINSTS:\nINSTS:\n");
  CHECK(summary(twice) == Strings{"ontology-syntax 3", "ontology-syntax 5"});
  Parsed reversed;
  ontology(reversed, "INSTS:\nDEFS:\n");
  CHECK(summary(reversed) == Strings{"ontology-syntax 1", "ontology-syntax 2"});
}

TEST_CASE("ontology: lexical errors are reported and skipped", "[files][ont]") {
  Parsed p;
  auto ont =
      ontology(p, "DEFS:\n(type cup % sub thing)\n(type \xff\xfe x)\n(type s \"open\nINSTS:\n");
  CHECK(summary(p) == Strings{"ontology-unknown-character 2", "invalid-utf8 3", "ontology-syntax 4",
                              "unterminated-string 4"});
  REQUIRE(ont.types.size() >= 2);
  CHECK(parent_names(ont.types[0]) == Strings{"thing"});
  CHECK(ont.types[1].name.text == "x");
}

TEST_CASE("ontology: an unterminated block comment swallows the rest", "[files][ont]") {
  Parsed p;
  auto ont = ontology(p, "DEFS:\n(type a)\n/* (type b)\nINSTS:\n");
  CHECK(summary(p) == Strings{"unterminated-comment 3", "ontology-syntax 4"});
  CHECK(ont.types.size() == 1);
}

TEST_CASE("ontology: a part of several files drops DEFS: and INSTS: lines", "[files][ont]") {
  Parsed p;
  auto ont = ontology(p,
                      "DEFS:\n"
                      "(type a)\n"
                      "(type lost) // DEFS: dropped with its line\n"
                      "   // INSTS: a comment that names a marker\n"
                      "(type b sub a)\n"
                      "INSTS:\n",
                      true);
  CHECK(summary(p) == Strings{"ontology-line-dropped 3"});
  REQUIRE(ont.types.size() == 2);
  CHECK(ont.types[1].name.text == "b");
  CHECK(ont.combined);
  // With its line dropped, the '/*' on line 2 is gone: `(type x) */` is read as code.
  Parsed q;
  auto lost = ontology(q, "(type a)\n/* DEFS:\n(type x) */\n", true);
  CHECK(summary(q) == Strings{"ontology-line-dropped 2", "ontology-unknown-character 3",
                              "ontology-unknown-character 3"});
  CHECK(lost.types.size() == 2);
}

TEST_CASE("ontology: instances fail in a combined ontology", "[files][ont]") {
  Parsed p;
  ontology(p, "DEFS:\n(type a)\nINSTS:\n(ind a1 a)\n", true);
  CHECK(summary(p) == Strings{"ontology-syntax 4"});
  Parsed lower;  // the combiner drops only the exact markers; `defs:` stays and breaks the file
  ontology(lower, "defs:\n(type a)\n", true);
  CHECK(summary(lower) == Strings{"ontology-syntax 1"});
}

// ---- .tokens -------------------------------------------------------------------------------

TEST_CASE("tokens: entries, fields and spans", "[files][tokens]") {
  Parsed p;
  auto file = tokens(p,
                     "# lemma :: parent construction :: extra constraints\n"
                     "table :: CountNounType :: self.m.category <-- @table\n"
                     "\n"
                     "   ## another comment\n"
                     "robot1 :: ProperNPInstance :: self.m.referent <-- @robot1 :: "
                     "self.m.gender<--@female\n"
                     "walk    :: SelfMotionType  :: self.m.speed <-- \".3\" :: self.argform <-- "
                     "NotTransitive\r\n"
                     "a_lot::Adverb::m.kind <-- \"\"\n");
  CHECK(summary(p).empty());
  REQUIRE(file.entries.size() == 4);
  const auto& table = file.entries[0];
  CHECK(table.lemma.text == "table");
  CHECK(table.parent.text == "CountNounType");
  REQUIRE(table.constraints.size() == 1);
  CHECK(table.constraints[0].chain.parts == Strings{"self", "m", "category"});
  CHECK(table.constraints[0].value.kind == ecgc::ast::Value::Kind::Ontology);
  CHECK(table.constraints[0].value.text == "table");
  CHECK(where(p, table.parent.span).column == 10);
  CHECK(where(p, table.constraints[0].value.span).column == 47);
  const auto& robot = file.entries[1];
  REQUIRE(robot.constraints.size() == 2);
  CHECK(robot.constraints[1].value.text == "female");
  CHECK(where(p, robot.lemma.span).line == 5);
  const auto& walk = file.entries[2];
  REQUIRE(walk.constraints.size() == 2);
  CHECK(walk.constraints[0].value.kind == ecgc::ast::Value::Kind::String);
  CHECK(walk.constraints[0].value.text == "\".3\"");
  CHECK(walk.constraints[1].value.kind == ecgc::ast::Value::Kind::Name);
  CHECK(file.entries[3].lemma.text == "a_lot");
  CHECK(file.entries[3].constraints[0].chain.parts == Strings{"m", "kind"});
  CHECK(file.entries[3].constraints[0].value.text == "\"\"");
}

TEST_CASE("tokens: every malformed entry is reported and left out", "[files][tokens]") {
  Parsed p;
  auto file = tokens(p,
                     "mug :: Noun\n"                           // 1: two fields
                     "mug :: Noun :: self.m.category @mug\n"   // 2: no <--
                     "mug :: Noun :: a <-- b <-- c\n"          // 3: two <--
                     "mug :: Noun :: self.m <--> self.x\n"     // 4: identification
                     "mug :: Noun :: self.m <-- self.m.x\n"    // 5: chain value
                     "mug :: Noun :: self..m <-- @mug\n"       // 6: bad chain
                     "mug :: Count Noun :: self.m <-- @mug\n"  // 7: bad parent
                     "mug :: Noun :: self.m <-- @mug ::\n"     // 8: empty constraint
                     "big mug :: Noun :: self.m <-- @mug\n"    // 9: blank in the lemma
                     "mug :: Noun :: self.m <-- 3\n"           // 10: not a value
                     " :: Noun :: self.m <-- @mug\n"           // 11: no lemma
                     "mug :: Noun :: <-- @mug\n"               // 12: no chain
                     "mug :: Noun :: self.m <--\n"             // 13: no value
                     "mug :: :: self.m <-- @mug\n"             // 14: no parent
                     "ok :: Noun :: self.m <-- @ok\n");
  Strings expected;
  for (int line = 1; line <= 14; ++line)
    expected.push_back("token-bad-format " + std::to_string(line));
  CHECK(summary(p) == expected);
  REQUIRE(file.entries.size() == 1);
  CHECK(file.entries[0].lemma.text == "ok");
  const auto& d = p.diags.items();
  CHECK(where(p, d[4].span).column == 27);  // the chain value
  CHECK(where(p, d[6].span).column == 8);   // the parent
}

// ---- garbage, for every reader ---------------------------------------------------------------

namespace {

using Reader = void (*)(Parsed&);

void read_ontology(Parsed& p) {
  ecgc::parse_ontology(p.file, p.sources, p.diags);
}
void read_combined(Parsed& p) {
  ecgc::parse_ontology(p.file, p.sources, p.diags, true);
}
void read_tokens(Parsed& p) {
  ecgc::parse_tokens(p.file, p.sources, p.diags);
}
void read_dictionary(Parsed& p) {
  ecgc::parse_morph_dictionary(p.file, p.sources, p.diags);
}
void read_table(Parsed& p) {
  ecgc::parse_inflection_table(p.file, p.sources, p.diags);
}
void read_mappings(Parsed& p) {
  ecgc::parse_mappings(p.file, p.sources, p.diags);
}
void read_prefs(Parsed& p) {
  ecgc::parse_prefs(p.file, p.sources, p.diags);
}

struct NamedReader {
  const char* name;
  Reader read;
};

constexpr NamedReader kReaders[] = {
    {"ontology", read_ontology}, {"combined ontology", read_combined},
    {"tokens", read_tokens},     {"ecgmorph", read_dictionary},
    {"morph table", read_table}, {"mappings", read_mappings},
    {"prefs", read_prefs},
};

std::string binary_bytes() {
  std::string s;
  std::mt19937 rng(42);
  for (int i = 0; i < 64 * 1024; ++i)
    s += static_cast<char>(rng() & 0xff);
  return s;
}

}  // namespace

TEST_CASE("garbage: every reader returns with diagnostics, never more than a cap",
          "[files][garbage]") {
  const std::string ten_mb_parens(10u << 20, '(');
  std::string ten_mb_words;
  while (ten_mb_words.size() < (10u << 20))
    ten_mb_words += "word :: ";
  std::string invalid_utf8;
  for (int i = 0; i < 2000; ++i)
    invalid_utf8 += "a \xc3\x28 b\n";
  const std::pair<const char*, std::string> inputs[] = {
      {"binary", binary_bytes()},
      {"empty", ""},
      {"blank", " \t\r\n\r\n\f"},
      {"10 MB of '('", ten_mb_parens},
      {"10 MB line of words", ten_mb_words},
      {"invalid UTF-8 on every line", invalid_utf8},
      {"CR only", "a\rb\rc :: d\r(type\r"},
      {"truncated", "DEFS:\n(type a sub"},
      {"NUL in the middle", std::string("DEFS:\n(type a)\0\nINSTS:\n", 23)},
  };
  for (const NamedReader& reader : kReaders) {
    for (const auto& [name, text] : inputs) {
      INFO(reader.name << " on " << name);
      Parsed p;
      add(p, text);
      reader.read(p);
      CHECK(p.diags.items().size() <= 101);
      if (std::string_view(name) == "binary" || std::string_view(name) == "NUL in the middle") {
        REQUIRE_FALSE(p.diags.items().empty());
        CHECK(p.diags.items().front().check == ecgc::CheckId::UnknownCharacter);
      }
    }
  }
}

TEST_CASE("garbage: deeply nested and truncated ontology statements", "[files][garbage]") {
  Parsed deep;
  std::string nested = "DEFS:\nINSTS:\n(fil r h ";
  for (int i = 0; i < 100000; ++i)
    nested += "(inst a fil (r ";
  ontology(deep, nested);
  CHECK(files_test::count_check(deep.diags, "ontology-syntax") >= 1);
  Parsed truncated;
  auto ont = ontology(truncated, "DEFS:\n(type a)\n(type b sub");
  CHECK(summary(truncated) == Strings{"ontology-syntax 3", "ontology-syntax 3"});
  CHECK(ont.types.size() == 1);
}

TEST_CASE("garbage: a byte-order mark is reported, and read as the ICSI readers do",
          "[files][garbage]") {
  const std::string bom = "\xEF\xBB\xBF";
  Parsed tok;
  auto file = tokens(tok, bom + "mug :: Noun :: self.m <-- @mug\n");
  CHECK(summary(tok) == Strings{"unknown-character 1"});
  REQUIRE(file.entries.size() == 1);
  CHECK(file.entries[0].lemma.text == bom + "mug");  // part of the lemma, as in the ICSI reader
  Parsed ont;
  ontology(ont, bom + "DEFS:\n(type a)\nINSTS:\n");
  CHECK(summary(ont) == Strings{"ontology-unknown-character 1"});  // skipped there
  CHECK(ont.diags.items()[0].message.find("U+FEFF") != std::string::npos);
  Parsed pr;
  add(pr, bom + "BEAM_SIZE = 3\n", "test.prefs");
  auto prefs = ecgc::parse_prefs(pr.file, pr.sources, pr.diags);
  CHECK(summary(pr) == Strings{"ignored-prefs-line 1", "unknown-character 1"});
  CHECK(prefs.setting("BEAM_SIZE") == nullptr);
}
