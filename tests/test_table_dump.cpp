// `ecgc dump`: the summary and the --cxn, --schema, --type and --word views, on the tiny
// grammar (whose facts are in tests/data/table/tiny/tiny.grm) and on compRobots.
#include "test_table_support.hpp"

using namespace table_test;

namespace {

// The tiny grammar's table, written once per run.
const std::string& tiny_table() {
  static const std::string path = [] {
    std::string p = scratch_dir("dump") + "/tiny.ecgt";
    REQUIRE_FALSE(ecgc::write_file_atomically(p, built(tiny_prefs()).bytes));
    return p;
  }();
  return path;
}

Run dump(const std::string& table, const std::string& args) {
  return run_ecgc("dump " + shell_quote(table) + " " + args);
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("dump: the summary", "[table][dump]") {
  Run r = dump(tiny_table(), "");
  INFO(r.output);
  REQUIRE(r.status == 0);
  construe::Table t = load(built(tiny_prefs()).bytes);
  CHECK(
      has(r.output, "grammar tiny.prefs: " + std::to_string(t.size_bytes()) + " bytes, checksum "));
  CHECK(has(r.output, std::to_string(t.types().size()) + " types, 6 schemas, 16 constructions "
                                                         "(4 phrasal, 7 lexical, 5 general)"));
  CHECK(has(r.output, "3 orths, 3 tokens, 6 word forms, 4 inflections, 7 lexical entries"));
  CHECK(has(r.output, "beam 5, analyses 2, multi-root penalty -3, robust no"));
}

TEST_CASE("dump: --cxn shows inherited constituents, order, constraints and the structure",
          "[table][dump]") {
  Run r = dump(tiny_table(), "--cxn CountedPhrase");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "construction CountedPhrase\n  kind: phrasal\n  parents: NounPhrase\n"));
  CHECK(has(r.output, "poles: constructional Agreement, form untyped, meaning Thing"));
  CHECK(has(r.output, "    q: NumberType   local 0.000000, omitted never"));
  CHECK(has(r.output, "    optional d: The   local -0.693147, omitted -0.693147"));
  CHECK(
      has(r.output,
          "    n: CountNounType   local 0.000000, omitted never, expansion -0.000000, after d a"));
  CHECK(has(r.output, "    d.f before n.f    [form, from NounPhrase]"));
  CHECK(has(r.output, "    a.f meets n.f    [form, from NounPhrase]"));
  CHECK(has(r.output, "  canonical feature structure:\n  root: #0 CountedPhrase\n"));
  CHECK(has(r.output, "    n: #8 CountNounType\n      features: -> #1\n      m: -> #2\n"));

  Run lexical = dump(tiny_table(), "--cxn UnknownWord");
  CHECK(has(lexical.output, "kind: lexical (the unknown-word fallback)"));
  CHECK(has(lexical.output, "orth: \"UNKNOWN-ITEM\""));
}

TEST_CASE("dump: --cxn on compRobots' DeterminerPlusKernel", "[table][dump][icsi]") {
  SKIP_WITHOUT(shared_grammars() + "/compRobots.prefs");
  std::string path = scratch_dir("dump-comprobots") + "/cr.ecgt";
  REQUIRE_FALSE(
      ecgc::write_file_atomically(path, built(shared_grammars() + "/compRobots.prefs").bytes));
  Run r = dump(path, "--cxn DeterminerPlusKernel");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "parents: Specifier2PlusKernel\n"));
  CHECK(has(r.output, "    s: Determiner   "));
  CHECK(has(r.output, "    k: Kernel   "));
  CHECK(has(r.output, ", after s, "));
  CHECK(has(r.output, "    s.f before k.f    [form, from Specifier2PlusKernel]\n"));
  CHECK(has(r.output, "    s: #15 Determiner\n      features: -> #1\n      m: -> #2\n"));
}

TEST_CASE("dump: --schema lists inherited roles with their origin", "[table][dump]") {
  Run r = dump(tiny_table(), "--schema Counted");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output,
            "schema Counted\n  parents: Thing\n  roles (inherited included):\n"
            "    value: untyped\n    category: @entity   from Thing\n"));
  CHECK(has(r.output, "    number: @number   from Thing\n"));
}

TEST_CASE("dump: --type shows a type's place in its lattice", "[table][dump]") {
  Run box = dump(tiny_table(), "--type @box");
  INFO(box.output);
  REQUIRE(box.status == 0);
  CHECK(has(box.output,
            "ontology type box\n  parents: entity\n  ancestors: Individual entity\n  subtypes:\n"));
  Run phrase = dump(tiny_table(), "--type Phrase");
  CHECK(has(phrase.output,
            "construction type Phrase\n  parents:\n  ancestors:\n  subtypes: NounPhrase "
            "CountedPhrase\n"));
  Run schema = dump(tiny_table(), "--type Counted");
  CHECK(has(schema.output, "schema type Counted\n  parents: Thing\n  ancestors: Thing\n"));
}

TEST_CASE("dump: --word shows orths, analyses and lexical entries", "[table][dump]") {
  Run the = dump(tiny_table(), "--word the");
  CHECK(the.output == "'the' is the orth of lexical construction The\n");
  Run balls = dump(tiny_table(), "--word balls");
  INFO(balls.output);
  CHECK(
      has(balls.output, "'balls' is a form of lemma 'ball' (Plural)\n  token -> CountNounType:\n"));
  CHECK(has(balls.output, "      number: #2 @plural\n"));
  CHECK(has(balls.output, "category: #"));
  CHECK(has(balls.output, " @ball\n"));
  Run moves = dump(tiny_table(), "--word moves");
  CHECK(has(moves.output, "'moves' is the orth of lexical construction Moves\n"));
  CHECK(
      has(moves.output, "(PresentTense,Singular,ThirdPerson): no token of the grammar takes it\n"));
  Run unknown = dump(tiny_table(), "--word blorp");
  CHECK(unknown.output == "'blorp' is not in the table (an unknown word)\n");
}

TEST_CASE("dump: errors", "[table][dump]") {
  Run cxn = dump(tiny_table(), "--cxn NoSuch");
  CHECK(cxn.status == 1);
  CHECK(cxn.output == "ecgc dump: no construction named 'NoSuch'\n");
  CHECK(dump(tiny_table(), "--schema NoSuch").status == 1);
  Run type = dump(tiny_table(), "--type @Phrase");  // '@' looks in the ontology only
  CHECK(type.status == 1);
  CHECK(has(type.output, "no type named '@Phrase'"));
  Run missing = run_ecgc("dump");
  CHECK(missing.status == 2);
  CHECK(has(missing.output, "missing TABLE argument"));

  std::string bad = scratch_dir("dump-bad") + "/bad.ecgt";
  std::vector<std::byte> bytes = built(tiny_prefs()).bytes;
  bytes[200] ^= std::byte{4};
  write_file(bad, bytes);
  Run r = dump(bad, "");
  CHECK(r.status == 2);
  CHECK(has(r.output, "ecgc dump: " + bad + ": checksum mismatch"));
}
