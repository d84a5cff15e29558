// The .ecgmorph dictionary, the .morph inflection table and the .mappings readers.
#include <catch2/catch.hpp>

#include "ecgc/checks.hpp"
#include "ecgc/parse.hpp"
#include "test_ecgc_files_support.hpp"

using files_test::add;
using files_test::Parsed;
using files_test::summary;
using Strings = std::vector<std::string>;

namespace {

ecgc::ast::MorphDictionary dictionary(Parsed& p, std::string text) {
  add(p, std::move(text), "test.ecgmorph");
  return ecgc::parse_morph_dictionary(p.file, p.sources, p.diags);
}

ecgc::ast::InflectionTable table(Parsed& p, std::string text) {
  add(p, std::move(text), "test.morph");
  return ecgc::parse_inflection_table(p.file, p.sources, p.diags);
}

ecgc::ast::MappingFile mappings(Parsed& p, std::string text) {
  add(p, std::move(text), "test.mappings");
  return ecgc::parse_mappings(p.file, p.sources, p.diags);
}

ecgc::LineCol where(const Parsed& p, const ecgc::Span& s) {
  return p.sources.line_col(s);
}

std::string text_of(const Parsed& p, const ecgc::Span& s) {
  return std::string(p.sources.text(p.file).substr(s.begin, s.end - s.begin));
}

}  // namespace

// ---- .ecgmorph -----------------------------------------------------------------------------

TEST_CASE("ecgmorph: word forms, lemmas and inflection sets", "[files][ecgmorph]") {
  Parsed p;
  auto dict = dictionary(p,
                         "table\ttable Singular\n"
                         "# a comment\n"
                         "\n"
                         "robot1  \trobot1 Singular\r\n"
                         "blent\tblend Singular/Rare/PastTense blend Rare/PastTense/Participle\r"
                         "sees  see ThirdPerson,Singular/PresentTense/Singular\n"
                         "box5 \t\tbox5 Singular   ");
  CHECK(summary(p).empty());
  REQUIRE(dict.forms.size() == 5);
  CHECK(dict.forms[0].form == "table");
  CHECK(dict.forms[0].line == 1);
  CHECK(dict.forms[1].form == "robot1");
  CHECK(dict.forms[1].line == 4);
  const auto& blent = dict.forms[2];
  CHECK(blent.line == 5);
  REQUIRE(blent.analyses.size() == 2);
  CHECK(blent.analyses[0].lemma == "blend");
  CHECK(blent.analyses[0].inflections == Strings{"PastTense", "Rare", "Singular"});
  CHECK(blent.analyses[1].inflections == Strings{"Participle", "PastTense", "Rare"});
  // ',' separates like '/', and the set keeps each name once.
  CHECK(dict.forms[3].analyses[0].inflections ==
        Strings{"PresentTense", "Singular", "ThirdPerson"});
  CHECK(dict.forms[3].line == 6);
  CHECK(text_of(p, dict.forms[4].span) == "box5 \t\tbox5 Singular");
}

TEST_CASE("ecgmorph: malformed lines are reported and skipped", "[files][ecgmorph]") {
  Parsed p;
  auto dict = dictionary(p,
                         "mug mug\n"                    // 1: two fields
                         "mugs mug Plural mug\n"        // 2: a lemma without inflection
                         "mugs mug Plural/\n"           // 3: empty inflection name
                         "mugs mug Plu?ral\n"           // 4: not a name
                         "mugs mug Plural,,Singular\n"  // 5: empty name between separators
                         "cups cup Plural\n");
  CHECK(summary(p) == Strings{"morph-bad-format 1", "morph-bad-format 2", "morph-bad-format 3",
                              "morph-bad-format 4", "morph-bad-format 5"});
  REQUIRE(dict.forms.size() == 1);
  CHECK(dict.forms[0].form == "cups");
  CHECK(where(p, p.diags.items()[1].span).column == 17);  // the dangling lemma
  CHECK(where(p, p.diags.items()[3].span).column == 10);  // the bad inflection name
}

TEST_CASE("ecgmorph: bytes that are not UTF-8 are read as U+FFFD, as the ICSI reader does",
          "[files][ecgmorph]") {
  Parsed p;
  auto dict = dictionary(p,
                         "corri\xf3\tcorrer PastTense/Singular\n"  // 1: Latin-1 form
                         "caf\xe9s caf\xe9 Plural\n"               // 2: form and lemma
                         "mugs mug Plu\xe9ral\n"                   // 3: in an inflection name
                         "cups cup Plural\n");
  CHECK(summary(p) == Strings{"morph-invalid-utf8 1", "morph-invalid-utf8 2", "morph-bad-format 3",
                              "morph-invalid-utf8 3"});
  REQUIRE(dict.forms.size() == 3);
  CHECK(dict.forms[0].form == "corri\xEF\xBF\xBD");
  CHECK(dict.forms[0].analyses[0].lemma == "correr");
  CHECK(dict.forms[1].form == "caf\xEF\xBF\xBDs");
  CHECK(dict.forms[1].analyses[0].lemma == "caf\xEF\xBF\xBD");
  CHECK(dict.forms[2].form == "cups");
  CHECK(where(p, p.diags.items()[0].span).column == 6);
  const ecgc::CheckInfo* info = ecgc::find_check("morph-invalid-utf8");
  REQUIRE(info != nullptr);
  CHECK(info->severity == ecgc::Severity::Warning);
}

// ---- .morph --------------------------------------------------------------------------------

TEST_CASE("inflection table: the layout of section 7.2", "[files][table]") {
  Parsed p;
  auto t = table(p,
                 "Constructional\n"
                 "Singular :: self.features.number, \"sg\" :: CountNounType\n"
                 "Plural :: self.features.number, \"pl\", self.voice, NotPassive :: CountNounType\n"
                 "# comment\n"
                 "  Meaning  \n"
                 "Singular :: self.m.count, @single :: CountNounType, HasNominalFeatures\n"
                 "Plural :: , :: CountNounType\n"
                 "FirstPerson,PresentTense,Singular :: , :: Verb\n"
                 "Constructional\n"  // a section may be reopened? No: reported below.
                 "FirstPerson,PresentTense,Singular :: , :: Verb\n");
  CHECK(summary(p) == Strings{"inflection-bad-format 9"});
  REQUIRE(t.entries.size() == 6);
  const auto& sg = t.entries[0];
  CHECK_FALSE(sg.meaning_section);
  CHECK(sg.key == "Singular");
  REQUIRE(sg.constraints.size() == 1);
  CHECK(sg.constraints[0].chain.parts == Strings{"self", "features", "number"});
  CHECK(sg.constraints[0].value.text == "\"sg\"");
  CHECK(text_of(p, sg.constraints[0].span) == "self.features.number, \"sg\"");
  REQUIRE(t.entries[1].constraints.size() == 2);
  CHECK(t.entries[1].constraints[1].value.kind == ecgc::ast::Value::Kind::Name);
  const auto& msg = t.entries[2];
  CHECK(msg.meaning_section);
  CHECK(msg.constraints[0].value.kind == ecgc::ast::Value::Kind::Ontology);
  REQUIRE(msg.constructions.size() == 2);
  CHECK(msg.constructions[1].text == "HasNominalFeatures");
  CHECK(where(p, msg.constructions[1].span).column == 53);
  CHECK(t.entries[3].constraints.empty());  // ',' means no constraints
  CHECK(t.entries[4].key == "FirstPerson,PresentTense,Singular");
  CHECK_FALSE(t.entries[5].meaning_section);
}

TEST_CASE("inflection table: malformed entries, and those the ICSI reader tolerates",
          "[files][table]") {
  Parsed p;
  auto t = table(p,
                 "Plural :: , :: Noun\n"  // 1: before a section: read as Constructional
                 "Constructional\n"
                 "Plural :: self.features.number\n"  // 3: two fields
                 "Plural :: , :: Noun :: Verb\n"     // 4: four: last dropped
                 "Singular,Plural :: , :: Noun\n"    // 5: not canonical
                 "Plural :: self.features.number, \"pl\", self.x :: Noun\n"  // 6: odd: x ignored
                 "Plural ::  :: Noun\n"                                      // 7: empty constraints
                 "Plural :: self.x, self.y :: Noun\n"                        // 8: chain value
                 "Plural :: self.x <-- @a, @b :: Noun\n"                     // 9: not a chain
                 "Plural :: , :: Noun,Verb\n"  // 10: one name 'Noun,Verb'
                 "Pl ural :: , :: Noun\n"      // 11: a blank in the key
                 "Plural :: , ::\n"            // 12: no constructions
                 "Meaning\n"
                 "Plural :: , :: Noun\n");
  CHECK(summary(p) == Strings{"inflection-before-section 1", "inflection-bad-format 3",
                              "inflection-repeated-key 4", "inflection-extra-field 4",
                              "inflection-in-one-section 5", "inflection-key-never-matches 5",
                              "inflection-repeated-key 6", "inflection-unpaired-item 6",
                              "inflection-empty-constraints 7", "inflection-repeated-key 7",
                              "inflection-bad-format 8", "inflection-bad-format 9",
                              "inflection-repeated-key 10", "inflection-in-one-section 11",
                              "inflection-key-never-matches 11", "inflection-bad-format 12"});
  // Entries 1, 4, 5, 6, 7, 10, 11 and the Meaning one are kept, read as the ICSI reader
  // reads them: the non-canonical key as written (so that it never matches), the odd list
  // without its unpaired item, the extra field dropped, 'Noun,Verb' as one name.
  REQUIRE(t.entries.size() == 8);
  CHECK(t.entries[0].key == "Plural");
  CHECK_FALSE(t.entries[0].meaning_section);
  REQUIRE(t.entries[1].constructions.size() == 1);
  CHECK(t.entries[1].constructions[0].text == "Noun");
  CHECK(t.entries[2].key == "Singular,Plural");
  REQUIRE(t.entries[3].constraints.size() == 1);
  CHECK(t.entries[3].constraints[0].value.text == "\"pl\"");
  CHECK(t.entries[4].constraints.empty());
  REQUIRE(t.entries[5].constructions.size() == 1);
  CHECK(t.entries[5].constructions[0].text == "Noun,Verb");
  CHECK(t.entries[6].key == "Pl ural");
  CHECK(t.entries[7].meaning_section);
}

TEST_CASE("inflection table: a doubled comma is read as one", "[files][table]") {
  Parsed p;
  auto t = table(p,
                 "Constructional\n"
                 "Plural :: self.a, \"pl\",, self.b, @x,,, :: Noun\n"
                 "Meaning\n"
                 "Plural :: , :: Noun\n");
  CHECK(summary(p) == Strings{"inflection-stray-comma 2", "inflection-stray-comma 2"});
  REQUIRE(t.entries.size() == 2);
  REQUIRE(t.entries[0].constraints.size() == 2);
  CHECK(t.entries[0].constraints[0].value.text == "\"pl\"");
  CHECK(t.entries[0].constraints[1].value.text == "x");
}

TEST_CASE("inflection table: sections and repeated keys", "[files][table]") {
  Parsed missing;
  table(missing, "Constructional\nPlural :: , :: Noun\n");
  CHECK(summary(missing) == Strings{"inflection-bad-format 2"});
  Parsed empty;
  table(empty, "");
  CHECK(summary(empty) == Strings{"inflection-bad-format 1", "inflection-bad-format 1"});
  Parsed repeated;
  table(repeated,
        "Constructional\n"
        "Plural :: self.a, \"x\" :: Noun\n"
        "Plural :: self.a, \"x\" :: Noun\n"
        "Meaning\n"
        "Plural :: self.m, @a :: Noun\n"
        "Plural :: self.m, @b :: Noun\n"
        "Singular :: , :: Noun\n");
  CHECK(summary(repeated) == Strings{"inflection-repeated-key 3", "inflection-repeated-key 6",
                                     "inflection-in-one-section 7"});
  const auto& d = repeated.diags.items();
  CHECK(d[0].message.find("same constraints") != std::string::npos);
  CHECK(d[1].message.find("other constraints") != std::string::npos);
  REQUIRE(d[1].notes.size() == 1);
  CHECK(where(repeated, d[1].notes[0].span).line == 5);
}

// ---- .mappings -----------------------------------------------------------------------------

TEST_CASE("mappings: ontology names to application names", "[files][mappings]") {
  Parsed p;
  auto m = mappings(p, "@violet :: $blue$\n\n@robot1 :: $robot1_instance$\r\nplain :: name\n");
  CHECK(summary(p).empty());
  REQUIRE(m.mappings.size() == 3);
  CHECK(m.mappings[0].ontology_name == "violet");
  CHECK(m.mappings[0].application_name == "blue");
  CHECK(m.mappings[1].application_name == "robot1_instance");
  CHECK(where(p, m.mappings[1].span).line == 3);
  CHECK(m.mappings[2].ontology_name == "plain");
}

TEST_CASE("mappings: malformed and repeated lines", "[files][mappings]") {
  Parsed p;
  auto m = mappings(p,
                    "@a::$b$\n"           // 1: no blanks around '::'
                    "// comment\n"        // 2: no comments
                    "@a :: $b$ :: $c$\n"  // 3: two separators
                    "@a :: $$\n"          // 4: empty application name
                    "@1a :: $b$\n"        // 5: not a type name
                    "@box :: $box$\n"
                    "@box :: $box$\n"      // 7: repeated
                    "@box :: $crate$\n");  // 8: conflicting
  CHECK(summary(p) == Strings{"mapping-bad-format 1", "mapping-bad-format 2",
                              "mapping-bad-format 3", "mapping-bad-format 4",
                              "mapping-bad-format 5", "mapping-repeated 7", "mapping-repeated 8"});
  CHECK(m.mappings.size() == 3);
  CHECK(p.diags.items()[1].message.find("no comments") != std::string::npos);
  CHECK(p.diags.items()[6].message.find("'box' and to 'crate'") != std::string::npos);
}
