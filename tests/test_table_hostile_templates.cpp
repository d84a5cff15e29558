// Hostile template records: a table's n-tuple templates (TemplateSetRecord and the sections
// after it) cut short, placed past the end, with an index or a type out of range or a value
// that contains itself, are refused by the loader with the section and the reason named,
// never read; any single changed byte of them is refused or, when the records stay
// consistent, read by the specializer without leaving the table. The table is the tiny
// grammar with a template file of every record kind (tests/data/table/tiny/tiny.templates).
#include <catch2/catch.hpp>

#include "construe/analyzer/analyzer.hpp"
#include "construe/specializer/specializer.hpp"
#include "table_exercise.hpp"
#include "test_table_support.hpp"

using namespace table_test;
using construe::Table;
using S = fmt::SectionId;

namespace {

std::string tiny_templates_prefs() {
  return std::string(CONSTRUE_SOURCE_DIR) + "/tests/data/table/tiny/tiny-templates.prefs";
}

const std::vector<std::byte>& good_bytes() {
  return built(tiny_templates_prefs()).bytes;
}

constexpr S kTemplateSections[] = {S::Templates,     S::TemplateSets,   S::TemplateGroups,
                                   S::TemplateFacts, S::TemplateFields, S::TemplateSources,
                                   S::TemplateSkips, S::TemplateMaps,   S::TemplateMapEntries,
                                   S::TemplateValues};

std::size_t entry_offset(S id) {
  return sizeof(fmt::Header) + (static_cast<std::size_t>(id) - 1) * sizeof(fmt::SectionEntry);
}

// The loader's error for the bytes, "" when it accepts them.
std::string refusal(std::vector<std::byte> bytes) {
  rechecksum(bytes);
  auto t = Table::from_bytes(std::move(bytes));
  return t ? std::string() : t.error().message;
}

std::string invalid(S id, const std::string& what) {
  return "table section '" + std::string(construe::section_name(id)) + "' is invalid: " + what;
}

// Sets the u32 at byte `field` of record `i` of section `id`.
std::vector<std::byte> with_field(S id, std::size_t i, std::size_t field, std::uint32_t v) {
  std::vector<std::byte> bytes = good_bytes();
  write_at(bytes, record_offset(bytes, id, i) + field, v);
  return bytes;
}

}  // namespace

TEST_CASE("the tiny templates compile into records with resolved types", "[table][templates]") {
  const Table t = load(good_bytes());
  REQUIRE(t.template_set() != nullptr);
  CHECK(t.template_set()->version == fmt::kTemplatesVersion);
  CHECK(t.str(t.template_set()->root_path) == "m");
  REQUIRE(t.template_groups().size() == 2);  // sorted by name
  CHECK(t.str(t.template_groups()[0].name) == "thing");
  CHECK(t.str(t.template_groups()[t.template_set()->root_group].name) == "utterance");
  REQUIRE(t.templates().size() == 3);
  const fmt::TemplateGroupRecord& utterance = t.template_groups()[1];
  CHECK(t.templates()[utterance.templates_begin].for_type ==
        t.find_type(fmt::Lattice::Schema, "Motion"));
  CHECK(t.templates()[utterance.templates_begin + 1].for_type == fmt::kNone);
  // `when mover.category is @entity`: the ontology type, not its name.
  const auto facts =
      t.template_facts().subspan(t.templates()[utterance.templates_begin].facts_begin,
                                 t.templates()[utterance.templates_begin].facts_count);
  REQUIRE(facts.size() == 3);
  CHECK(facts[0].op == static_cast<std::uint32_t>(fmt::FactOp::Exists));
  CHECK(facts[1].op == static_cast<std::uint32_t>(fmt::FactOp::Is));
  CHECK(facts[1].type == t.find_type(fmt::Lattice::Ontology, "entity"));
  CHECK(facts[2].op == static_cast<std::uint32_t>(fmt::FactOp::Same));
  REQUIRE(t.template_maps().size() == 1);
  CHECK(t.template_map_entries()[0].type == t.find_type(fmt::Lattice::Ontology, "box"));
  CHECK(t.str(t.template_map_entries()[1].text) == "ball");
  auto s = construe::Specializer::create(t);
  INFO((s ? std::string() : s.error().message));
  CHECK(s);
}

TEST_CASE("a template section cut short or past the end of the file is refused",
          "[table][templates][hostile]") {
  for (S id : kTemplateSections) {
    const std::string name(construe::section_name(id));
    INFO(name);
    const fmt::SectionEntry e = section_of(good_bytes(), id);
    std::vector<std::byte> longer = good_bytes();
    write_at(longer, entry_offset(id) + offsetof(fmt::SectionEntry, count),
             std::uint64_t{e.count + longer.size() / e.record_size + 1});
    CHECK(refusal(longer) == "table section '" + name + "' runs past the end of the file");

    std::vector<std::byte> past = good_bytes();
    write_at(past, entry_offset(id) + offsetof(fmt::SectionEntry, offset),
             std::uint64_t{past.size() + 8});
    CHECK(refusal(past) == "table section '" + name + "' starts at a bad offset");

    std::vector<std::byte> smaller = good_bytes();
    write_at(smaller, entry_offset(id) + offsetof(fmt::SectionEntry, record_size),
             std::uint32_t{e.record_size - 4});
    CHECK(refusal(smaller) == "table section '" + name + "' has records of " +
                                  std::to_string(e.record_size - 4) + " bytes, expected " +
                                  std::to_string(e.record_size));
  }
}

TEST_CASE("an index, type or kind out of range in a template record is refused with a reason",
          "[table][templates][hostile]") {
  constexpr std::uint32_t kFar = 0x7ffffff0u;  // no section is that long; not kNone
  struct Case {
    S id;
    std::size_t field;
    std::string reason;
  };
  const Case cases[] = {
      {S::TemplateSets, offsetof(fmt::TemplateSetRecord, root_group), "a bad root path or group"},
      {S::TemplateSets, offsetof(fmt::TemplateSetRecord, root_path), "a bad root path or group"},
      {S::TemplateGroups, offsetof(fmt::TemplateGroupRecord, templates_count),
       "a bad name or template range"},
      {S::Templates, offsetof(fmt::TemplateRecord, for_type), "a bad type or guard or field range"},
      {S::Templates, offsetof(fmt::TemplateRecord, fields_begin),
       "a bad type or guard or field range"},
      {S::TemplateFacts, offsetof(fmt::TemplateFactRecord, op),
       "a bad operator, path, operand or type"},
      {S::TemplateFacts, offsetof(fmt::TemplateFactRecord, type),
       "a bad operator, path, operand or type"},
      {S::TemplateFields, offsetof(fmt::TemplateFieldRecord, constant),
       "a bad name, flag, value, map, type or range"},
      {S::TemplateFields, offsetof(fmt::TemplateFieldRecord, flags),
       "a bad name, flag, value, map, type or range"},
      {S::TemplateSources, offsetof(fmt::TemplateSourceRecord, conversion),
       "a bad path, conversion or group"},
      {S::TemplateSkips, 0, "a bad type"},
      {S::TemplateMaps, offsetof(fmt::TemplateMapRecord, entries_begin),
       "a bad name, entry range or default"},
      {S::TemplateMapEntries, offsetof(fmt::TemplateMapEntryRecord, value),
       "a bad type, key or value"},
      {S::TemplateValues, offsetof(fmt::TemplateValueRecord, text),
       "a bad kind, string or children range"},
  };
  for (const Case& c : cases) {
    INFO(construe::section_name(c.id) << " at byte " << c.field);
    CHECK(refusal(with_field(c.id, 0, c.field, kFar)) == invalid(c.id, c.reason));
  }
  // A source converted by a group that does not exist.
  const Table t = load(good_bytes());
  std::size_t by_group = 0;
  while (t.template_sources()[by_group].group == fmt::kNone)
    ++by_group;
  CHECK(refusal(with_field(S::TemplateSources, by_group, offsetof(fmt::TemplateSourceRecord, group),
                           2)) == invalid(S::TemplateSources, "a bad path, conversion or group"));
  // Templates of a newer version: the records' meaning may have changed.
  CHECK(refusal(with_field(S::TemplateSets, 0, offsetof(fmt::TemplateSetRecord, version),
                           fmt::kTemplatesVersion + 1)) ==
        invalid(S::TemplateSets,
                "template records of another version; rebuild the table with ecgc build"));
}

TEST_CASE("a template value that contains itself is refused", "[table][templates][hostile]") {
  const Table t = load(good_bytes());
  std::uint32_t container = 0;
  while (t.template_values()[container].kind != static_cast<std::uint32_t>(fmt::ValueKind::Object))
    ++container;
  for (std::uint32_t begin : {container, std::uint32_t{0}}) {
    INFO("children from " << begin);
    CHECK(refusal(with_field(S::TemplateValues, container,
                             offsetof(fmt::TemplateValueRecord, children_begin), begin)) ==
          invalid(S::TemplateValues, "a bad kind, string or children range"));
  }
}

TEST_CASE("every changed byte of the template records is refused or read safely",
          "[table][templates][hostile]") {
  const std::vector<std::byte>& good = good_bytes();
  const Table intact = load(good);
  construe::Analyzer analyzer(intact);
  const auto analysis = analyzer.analyze("the box moves");
  REQUIRE(analysis.ok);
  REQUIRE_FALSE(analysis.analyses.empty());
  std::size_t accepted = 0, refused = 0;
  for (S id : kTemplateSections) {
    const fmt::SectionEntry e = section_of(good, id);
    const std::size_t end = e.offset + e.count * e.record_size;
    for (std::size_t i = e.offset; i < end; ++i) {
      for (std::byte mask : {std::byte{0xff}, std::byte{0x01}}) {
        std::vector<std::byte> bytes = good;
        bytes[i] ^= mask;
        rechecksum(bytes);
        auto t = Table::from_bytes(std::move(bytes));
        if (!t) {
          ++refused;
          CHECK_FALSE(t.error().message.empty());
          continue;
        }
        ++accepted;
        construe::fuzz::exercise_table(t.value());
        auto s = construe::Specializer::create(t.value());
        if (!s) continue;  // refused with a reason: a map the task needs went bad
        // The SemSpec is of the intact table: the same types and strings, as only the
        // template records differ.
        const auto n = s.value().specialize(analysis.analyses.front().semspec, "the box moves");
        CHECK(n.is_object());
      }
    }
  }
  WARN(accepted << " changes accepted, " << refused << " refused");
  CHECK(refused > 0);
}

// The fuzz seed with templates must stay a table of the current format with the same
// template records: after a format change rebuild it with
//   ecgc build tests/data/table/tiny/tiny-templates.prefs
//     -o tools/fuzz/corpus/table/tiny-templates.ecgt
TEST_CASE("the committed fuzz seed with templates is the tiny templates' current table",
          "[table][templates]") {
  auto seed = Table::open(std::string(CONSTRUE_SOURCE_DIR) +
                          "/tools/fuzz/corpus/table/tiny-templates.ecgt");
  INFO((seed ? std::string() : seed.error().message) << "\nrebuild the seed (see above)");
  REQUIRE(seed);
  const Table built_now = load(good_bytes());
  REQUIRE(seed.value().template_set() != nullptr);
  for (S id : kTemplateSections) {
    INFO(construe::section_name(id));
    CHECK(section_of(good_bytes(), id).count ==
          section_of(read_file(std::string(CONSTRUE_SOURCE_DIR) +
                               "/tools/fuzz/corpus/table/tiny-templates.ecgt"),
                     id)
              .count);
  }
  CHECK(seed.value().templates().size() == built_now.templates().size());
}
