// Round trip: what the front end resolved is found, equal, through the loaded table
// (ecgc::compare_with_table walks both), for the ICSI grammars, the project's own grammars
// and the tiny test grammar; spot checks of flattening against facts read off the grammar
// sources by hand; and proof that the comparison does report a damaged table.
#include <algorithm>
#include <set>

#include "test_table_support.hpp"
#include "verify/verify.hpp"

using namespace table_test;
using construe::Table;
using construe::TypeId;

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines)
    out += l + "\n";
  return out;
}

// Compares through an in-memory table and through a mapped file of the same bytes.
void check_round_trip(const std::string& prefs, const std::string& scratch_name) {
  const Built& b = built(prefs);
  Table t = load(b.bytes);
  std::vector<std::string> diffs = ecgc::compare_with_table(b.grammar, b.project, t);
  INFO(joined(diffs));
  CHECK(diffs.empty());
  CHECK(t.constructions().size() == b.grammar.constructions.size());
  CHECK(t.schemas().size() == b.grammar.schemas.size());

  std::string path = scratch_dir(scratch_name) + "/table.ecgt";
  REQUIRE_FALSE(ecgc::write_file_atomically(path, b.bytes).has_value());
  auto mapped = Table::open(path);
  REQUIRE(mapped);
  CHECK(ecgc::compare_with_table(b.grammar, b.project, mapped.value()).empty());
  CHECK(mapped.value().checksum() == t.checksum());
}

// The node a path of roles leads to from the root of a feature structure.
std::optional<std::uint32_t> walk(const Table& t, std::uint32_t begin, std::uint32_t count,
                                  const std::vector<std::string>& path) {
  auto nodes = t.nodes(begin, count);
  if (nodes.empty()) return std::nullopt;
  std::uint32_t at = 0;
  for (const std::string& role : path) {
    auto arcs = t.arcs(nodes[at]);
    auto it = std::find_if(arcs.begin(), arcs.end(),
                           [&](const fmt::ArcRecord& a) { return t.str(a.role) == role; });
    if (it == arcs.end()) return std::nullopt;
    at = it->target;
  }
  return at;
}

std::string node_type(const Table& t, std::uint32_t begin, std::uint32_t count,
                      const std::vector<std::string>& path) {
  auto n = walk(t, begin, count, path);
  if (!n) return "(no such path)";
  std::uint32_t type = t.nodes(begin, count)[*n].type;
  return type == fmt::kNone ? "untyped" : std::string(t.type_name(type));
}

const fmt::ConstructionRecord& construction_named(const Table& t, std::string_view name) {
  auto id = t.find_type(fmt::Lattice::Construction, name);
  INFO("construction " << name);
  REQUIRE(id);
  return t.construction(t.construction_of(*id));
}

std::vector<std::string> texts(const Table& t, std::uint32_t begin, std::uint32_t count) {
  std::vector<std::string> out;
  for (std::uint32_t s : t.constraint_texts(begin, count))
    out.emplace_back(t.str(s));
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

TEST_CASE("round trip: compRobots.prefs", "[table][roundtrip][icsi]") {
  SKIP_WITHOUT(shared_grammars() + "/compRobots.prefs");
  check_round_trip(shared_grammars() + "/compRobots.prefs", "roundtrip-comprobots");
}

TEST_CASE("round trip: core.prefs", "[table][roundtrip][icsi]") {
  SKIP_WITHOUT(shared_grammars() + "/core.prefs");
  check_round_trip(shared_grammars() + "/core.prefs", "roundtrip-core");
}

TEST_CASE("round trip: the tiny test grammar", "[table][roundtrip]") {
  check_round_trip(tiny_prefs(), "roundtrip-tiny");
}

TEST_CASE("round trip: the project's own grammars, built in process and by the build",
          "[table][roundtrip][project]") {
  int present = 0;
  for (const std::string& name : kProjectGrammars) {
    if (!fs::exists(project_prefs(name))) continue;
    ++present;
    DYNAMIC_SECTION(name) {
      check_round_trip(project_prefs(name), "roundtrip-" + name);
      // The table the normal build wrote into build/share, when it has been built.
      if (fs::exists(project_table(name))) {
        auto shipped = Table::open(project_table(name));
        REQUIRE(shipped);
        const Built& b = built(project_prefs(name));
        std::vector<std::string> diffs =
            ecgc::compare_with_table(b.grammar, b.project, shipped.value());
        INFO(project_table(name) << " (rebuild it if its grammar changed since)\n"
                                 << joined(diffs));
        CHECK(diffs.empty());
      } else {
        WARN(project_table(name) << " is not built yet: only the in-process table was compared");
      }
    }
  }
  if (present == 0) WARN("skipped: no grammar under grammars/ has its prefs file yet");
}

// Inheritance in Specifier2PlusKernel / DeterminerPlusKernel (core/nominal/nominal-kernel.grm):
// DeterminerPlusKernel declares only `s: Determiner`; `k: Kernel`, the order `s.f before
// k.f` and the meaning and feature identifications come from its parent.
TEST_CASE("flattening: the inherited constituents and constraints of DeterminerPlusKernel",
          "[table][flatten][icsi]") {
  SKIP_WITHOUT(shared_grammars() + "/compRobots.prefs");
  Table t = load(built(shared_grammars() + "/compRobots.prefs").bytes);
  const fmt::ConstructionRecord& r = construction_named(t, "DeterminerPlusKernel");
  CHECK((r.flags & fmt::kPhrasal) != 0);
  REQUIRE(t.parents(r.type).size() == 1);
  CHECK(t.type_name(t.parents(r.type)[0]) == "Specifier2PlusKernel");

  auto ks = t.constituents(r);
  REQUIRE(ks.size() == 2);
  CHECK(t.str(ks[0].name) == "s");
  CHECK(t.type_name(ks[0].type) == "Determiner");  // narrowed from SpecifierPhrase
  CHECK(t.str(ks[1].name) == "k");
  CHECK(t.type_name(ks[1].type) == "Kernel");  // inherited
  CHECK(ks[0].predecessors == 0);
  CHECK(ks[1].predecessors == 1u);  // s before k
  CHECK((ks[0].flags & fmt::kOptional) == 0);

  std::vector<std::string> cs = texts(t, r.constraints_begin, r.constraints_count);
  CHECK(cs.size() == 5);
  CHECK(contains(cs, "s.f before k.f    [form, from Specifier2PlusKernel]"));
  CHECK(contains(cs, "self.m <--> k.m    [meaning, from Specifier2PlusKernel]"));
  CHECK(
      contains(cs, "self.features <--> s.features    [constructional, from Specifier2PlusKernel]"));

  // The identifications are in the canonical feature structure: self.m, k.m and s.m are one
  // node, and so are the three `features`.
  auto m = walk(t, r.nodes_begin, r.nodes_count, {"m"});
  REQUIRE(m);
  CHECK(walk(t, r.nodes_begin, r.nodes_count, {"k", "m"}) == m);
  CHECK(walk(t, r.nodes_begin, r.nodes_count, {"s", "m"}) == m);
  CHECK(walk(t, r.nodes_begin, r.nodes_count, {"s", "features"}) ==
        walk(t, r.nodes_begin, r.nodes_count, {"features"}));
  CHECK(r.meaning_node == *m);
  CHECK(node_type(t, r.nodes_begin, r.nodes_count, {"m"}) == "RD");
  CHECK(ks[0].slot_node == *walk(t, r.nodes_begin, r.nodes_count, {"s"}));
  // Its fillers are at or below Determiner.
  for (std::uint32_t c = 0; c < t.constructions().size(); ++c) {
    bool filler = (t.fillers(ks[0])[c / 64] >> (c % 64)) & 1u;
    if (filler) CHECK(t.subtype(t.construction(c).type, ks[0].type));
  }
}

// Container (core/schemas-core/schemas-image.grm): subcase of Artifact and BoundedObject,
// own roles contents and scale; Artifact adds creator and material, Entity (above
// PhysicalEntity) entityType, BoundedObject boundedObject.
TEST_CASE("flattening: the inherited roles of schema Container", "[table][flatten][icsi]") {
  SKIP_WITHOUT(shared_grammars() + "/compRobots.prefs");
  Table t = load(built(shared_grammars() + "/compRobots.prefs").bytes);
  auto id = t.find_type(fmt::Lattice::Schema, "Container");
  REQUIRE(id);
  const fmt::SchemaRecord& s = t.schemas()[*id - t.lattice(fmt::Lattice::Schema).first_type];
  std::map<std::string, std::pair<std::string, std::string>> roles;  // name -> (type, from)
  for (const fmt::RoleRecord& r : t.roles(s)) {
    roles[std::string(t.str(r.name))] = {
        r.type == fmt::kNone ? "untyped" : std::string(t.type_name(r.type)),
        std::string(t.type_name(r.declared_in))};
  }
  CHECK(roles["contents"] == std::pair<std::string, std::string>{"RD", "Container"});
  CHECK(roles["scale"] == std::pair<std::string, std::string>{"Scale", "Container"});
  CHECK(roles["creator"] == std::pair<std::string, std::string>{"untyped", "Artifact"});
  CHECK(roles["material"].second == "Artifact");
  CHECK(roles["entityType"] == std::pair<std::string, std::string>{"entity", "Entity"});
  CHECK(roles["boundedObject"] == std::pair<std::string, std::string>{"RD", "BoundedObject"});
  auto artifact = t.find_type(fmt::Lattice::Schema, "Artifact");
  auto entity = t.find_type(fmt::Lattice::Schema, "Entity");
  REQUIRE((artifact && entity));
  CHECK(t.subtype(*id, *artifact));
  CHECK(t.subtype(*id, *entity));
  CHECK_FALSE(t.subtype(*entity, *id));
  std::vector<std::string> cs = texts(t, s.constraints_begin, s.constraints_count);
  CHECK(contains(cs, "entityType <-- @container    [from Container]"));
  CHECK(contains(cs, "boundedObject.ontological-category <-- @container    [from BoundedObject]"));
}

// compRobots/testing.tokens: `box :: ContainerNoun :: self.m.ontological-category <-- @box`;
// core/celex.ecgmorph: `boxes  box Plural box Singular/PresentTense/ThirdPerson`.
TEST_CASE("flattening: a word form's analyses and a token's lexical entry",
          "[table][flatten][icsi]") {
  SKIP_WITHOUT(shared_grammars() + "/compRobots.prefs");
  Table t = load(built(shared_grammars() + "/compRobots.prefs").bytes);
  const fmt::FormRecord* f = t.form("boxes");
  REQUIRE(f);
  std::set<std::pair<std::string, std::string>> analyses;
  for (const fmt::AnalysisRecord& a : t.analyses(*f)) {
    analyses.emplace(t.str(a.lemma), t.str(t.inflections()[a.inflection].key));
  }
  CHECK(analyses == std::set<std::pair<std::string, std::string>>{
                        {"box", "Plural"}, {"box", "PresentTense,Singular,ThirdPerson"}});
  CHECK(t.form("boxez") == nullptr);

  const fmt::AnalysisRecord* plural = nullptr;
  for (const fmt::AnalysisRecord& a : t.analyses(*f)) {
    if (t.str(t.inflections()[a.inflection].key) == "Plural") plural = &a;
  }
  REQUIRE(plural);
  auto entries = t.entries("box", plural->inflection);
  REQUIRE(entries.size() == 1);
  const fmt::LexEntryRecord& e = entries[0];
  CHECK(t.construction_name(e.construction) == "ContainerNoun");
  REQUIRE(e.token != fmt::kNone);
  CHECK(t.str(t.tokens()[e.token].lemma) == "box");
  // The token's constraint, and the parent's, in the entry's feature structure.
  CHECK(node_type(t, e.nodes_begin, e.nodes_count, {"m", "ontological-category"}) == "box");
  CHECK(t.lattice_of(t.nodes(e.nodes_begin, e.nodes_count)[*walk(t, e.nodes_begin, e.nodes_count,
                                                                 {"m", "ontological-category"})]
                         .type) == fmt::Lattice::Ontology);
  // The Plural inflection of core.morph sets features.number to "plural".
  auto number = walk(t, e.nodes_begin, e.nodes_count, {"features", "number"});
  REQUIRE(number);
  CHECK(t.str(t.nodes(e.nodes_begin, e.nodes_count)[*number].atom) == "plural");
}

// The tiny grammar's own facts (tests/data/table/tiny/tiny.grm).
TEST_CASE("flattening: the tiny grammar's inherited constituents, order and orths",
          "[table][flatten]") {
  Table t = load(built(tiny_prefs()).bytes);
  const fmt::ConstructionRecord& r = construction_named(t, "CountedPhrase");
  std::vector<std::string> names;
  for (const fmt::ConstituentRecord& k : t.constituents(r))
    names.emplace_back(t.str(k.name));
  CHECK(names == std::vector<std::string>{"q", "d", "a", "n"});  // own first, then inherited
  auto ks = t.constituents(r);
  CHECK((ks[1].flags & fmt::kOptional) != 0);
  CHECK((ks[1].flags & fmt::kOmissible) != 0);
  CHECK((ks[3].flags & fmt::kOmissible) == 0);
  CHECK(ks[3].predecessors == 0b0110u);  // d before n, a meets n
  CHECK(ks[3].meets_before == 0b0100u);
  CHECK(ks[2].predecessors == 0b0010u);  // `d before n` reaches the start of the chain a-n
  CHECK(walk(t, r.nodes_begin, r.nodes_count, {"a", "m"}) ==
        walk(t, r.nodes_begin, r.nodes_count, {"m"}));

  auto moves = t.orths("moves");
  REQUIRE(moves.size() == 1);
  CHECK(t.construction_name(moves[0].construction) == "Moves");
  CHECK(t.orths("*").empty());             // token parents are not words
  CHECK(t.orths("UNKNOWN-ITEM").empty());  // the fallback is not a word either
  const fmt::ParametersRecord& p = t.parameters();
  CHECK(t.construction_name(p.root) == "ROOT");
  CHECK(t.construction_name(p.unknown_word) == "UnknownWord");
  CHECK(p.beam_size == 5);
  CHECK(p.num_analyses == 2);
  REQUIRE(p.number_plural != fmt::kNone);
  CHECK(t.construction_name(t.all_entries()[p.number_plural].construction) == "NumberType");
  CHECK(t.mappings().size() == 2);
  REQUIRE(t.examples().size() == 2);
  CHECK(t.str(t.examples()[0]) == "the box moves");
}

TEST_CASE("round trip: the comparison reports a damaged table", "[table][roundtrip]") {
  const Built& b = built(tiny_prefs());
  const fmt::SectionEntry strings = section_of(b.bytes, fmt::SectionId::StringBytes);
  const std::string all(reinterpret_cast<const char*>(b.bytes.data() + strings.offset),
                        strings.count);

  SECTION("a renamed construction") {
    std::vector<std::byte> bytes = b.bytes;
    std::size_t at = all.find("CountedPhrase");
    REQUIRE(at != std::string::npos);
    bytes[strings.offset + at] = std::byte{'K'};
    rechecksum(bytes);
    std::vector<std::string> diffs = ecgc::compare_with_table(b.grammar, b.project, load(bytes));
    INFO(joined(diffs));
    CHECK(std::any_of(diffs.begin(), diffs.end(), [](const std::string& d) {
      return d.find("CountedPhrase") != std::string::npos &&
             d.find("KountedPhrase") != std::string::npos;
    }));
  }
  SECTION("a word form analysed as another lemma") {
    std::vector<std::byte> bytes = b.bytes;
    std::size_t a0 = record_offset(bytes, fmt::SectionId::Analyses, 0);
    auto a = read_at<fmt::AnalysisRecord>(bytes, a0);
    a.inflection = (a.inflection + 1) %
                   static_cast<std::uint32_t>(section_of(bytes, fmt::SectionId::Inflections).count);
    write_at(bytes, a0, a);
    rechecksum(bytes);
    std::vector<std::string> diffs = ecgc::compare_with_table(b.grammar, b.project, load(bytes));
    INFO(joined(diffs));
    CHECK(std::any_of(diffs.begin(), diffs.end(), [](const std::string& d) {
      return d.find("analyses of word form") != std::string::npos;
    }));
  }
  SECTION("a constituent of another type") {
    std::vector<std::byte> bytes = b.bytes;
    std::size_t k0 = record_offset(bytes, fmt::SectionId::Constituents, 0);
    auto k = read_at<fmt::ConstituentRecord>(bytes, k0);
    const Table t = load(b.bytes);
    k.type = t.find_type(fmt::Lattice::Construction, "Word").value();
    write_at(bytes, k0, k);
    rechecksum(bytes);
    std::vector<std::string> diffs = ecgc::compare_with_table(b.grammar, b.project, load(bytes));
    CHECK_FALSE(diffs.empty());
  }
  SECTION("a lost subtype relation") {
    std::vector<std::byte> bytes = b.bytes;
    const Table t = load(b.bytes);
    TypeId box = t.find_type(fmt::Lattice::Ontology, "box").value();
    TypeId entity = t.find_type(fmt::Lattice::Ontology, "entity").value();
    const fmt::LatticeRecord& l = t.lattice(fmt::Lattice::Ontology);
    std::size_t word =
        l.ancestors_begin + (box - l.first_type) * l.words_per_set + (entity - l.first_type) / 64;
    std::size_t at = record_offset(bytes, fmt::SectionId::Ancestors, word);
    write_at(
        bytes, at,
        read_at<std::uint64_t>(bytes, at) & ~(std::uint64_t{1} << ((entity - l.first_type) % 64)));
    rechecksum(bytes);
    const Table damaged = load(bytes);
    CHECK_FALSE(damaged.subtype(box, entity));
    std::vector<std::string> diffs = ecgc::compare_with_table(b.grammar, b.project, damaged);
    CHECK(std::any_of(diffs.begin(), diffs.end(), [](const std::string& d) {
      return d.find("subtype relation of box and entity") != std::string::npos;
    }));
  }
}

// The number entries (NumberType with Singular and Plural) are named by the parameters
// number_singular and number_plural, also when an inflection does not admit NumberType and
// its entry is left uninflected.
TEST_CASE("lowering: the number entries behind number_singular and number_plural",
          "[table][lowering]") {
  auto key_of = [](const Table& t, std::uint32_t entry) {
    std::uint32_t i = t.all_entries()[entry].inflection;
    return i == fmt::kNone ? std::string("(uninflected)")
                           : std::string(t.str(t.inflections()[i].key));
  };
  SECTION("both inflections admit NumberType") {
    Table t = load(built(tiny_prefs()).bytes);
    const fmt::ParametersRecord& p = t.parameters();
    REQUIRE((p.number_singular != fmt::kNone && p.number_plural != fmt::kNone));
    CHECK(key_of(t, p.number_singular) == "Singular");
    CHECK(key_of(t, p.number_plural) == "Plural");
  }
  SECTION("Plural does not admit NumberType") {
    std::string dir = scratch_dir("numbers");
    fs::copy(fs::path(tiny_prefs()).parent_path(), dir, fs::copy_options::recursive);
    std::ofstream(dir + "/tiny.morph", std::ios::trunc)
        << "Constructional\nSingular :: self.features.number, @singular :: CountNounType, "
           "NumberType\n"
           "Plural :: self.features.number, @plural :: CountNounType\nPositive :: , :: "
           "AdjectiveType\n"
           "Meaning\nSingular :: , :: CountNounType, NumberType\nPlural :: , :: CountNounType\n"
           "Positive :: , :: AdjectiveType\n";
    std::unique_ptr<Built> b = build(dir + "/tiny.prefs");
    INFO(b->messages);
    REQUIRE(b->ok);
    Table t = load(b->bytes);
    const fmt::ParametersRecord& p = t.parameters();
    REQUIRE((p.number_singular != fmt::kNone && p.number_plural != fmt::kNone));
    CHECK(p.number_singular != p.number_plural);
    CHECK(key_of(t, p.number_singular) == "Singular");
    CHECK(key_of(t, p.number_plural) == "(uninflected)");
    CHECK(t.construction_name(t.all_entries()[p.number_plural].construction) == "NumberType");
  }
}

// The fuzz target's seed (tools/fuzz/corpus/table/tiny.ecgt) must stay a valid table of
// the current format, equal to the tiny grammar: rebuild it after a format change with
//   ecgc build tests/data/table/tiny/tiny.prefs -o tools/fuzz/corpus/table/tiny.ecgt
TEST_CASE("round trip: the committed fuzz seed is the tiny grammar's current table",
          "[table][roundtrip]") {
  std::string seed = std::string(CONSTRUE_SOURCE_DIR) + "/tools/fuzz/corpus/table/tiny.ecgt";
  auto t = Table::open(seed);
  INFO((t ? std::string() : t.error().message) << "\nrebuild the seed (see the comment above)");
  REQUIRE(t);
  const Built& b = built(tiny_prefs());
  std::vector<std::string> diffs = ecgc::compare_with_table(b.grammar, b.project, t.value());
  INFO(joined(diffs));
  CHECK(diffs.empty());
}
