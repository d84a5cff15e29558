// Lowering of the n-tuple templates (ecgc/template_set.hpp) into the table's template records
// (construe/table_format.hpp, TemplateSetRecord and after): names become indices and
// TypeIds, JSON constants trees of value records.
#include <bit>
#include <cstring>
#include <unordered_map>

#include "ecgc/template_set.hpp"
#include "lower_internal.hpp"

namespace ecgc::lower {

namespace {

using nlohmann::json;
using S = fmt::SectionId;

// Builds the records in memory first: a value's children are written after it, contiguous,
// which needs the parent's record to be finished later.
struct TemplateLowering {
  Lowering& L;
  std::vector<fmt::TemplateValueRecord> values;
  std::unordered_map<std::string, std::uint32_t> group_index, map_index;

  std::uint32_t value(const json& v) {
    const auto at = static_cast<std::uint32_t>(values.size());
    values.push_back(record(v, fmt::kNone));
    fill_children(at, v);
    return at;
  }
  std::uint32_t value(const std::optional<json>& v) { return v ? value(*v) : fmt::kNone; }

  fmt::TemplateValueRecord record(const json& v, std::uint32_t key) {
    fmt::TemplateValueRecord r{};
    r.key = key;
    r.text = fmt::kNone;
    r.children_begin = 0;
    r.children_count = 0;
    using K = fmt::ValueKind;
    K kind = K::Null;
    if (v.is_boolean()) {
      kind = v.get<bool>() ? K::True : K::False;
    } else if (v.is_number_unsigned()) {
      kind = K::Unsigned;
      r.bits = v.get<std::uint64_t>();
    } else if (v.is_number_integer()) {
      kind = K::Integer;
      r.bits = static_cast<std::uint64_t>(v.get<std::int64_t>());
    } else if (v.is_number_float()) {
      kind = K::Float;
      r.bits = std::bit_cast<std::uint64_t>(v.get<double>());
    } else if (v.is_string()) {
      kind = K::String;
      r.text = L.w.intern(v.get<std::string>());
    } else if (v.is_array()) {
      kind = K::Array;
    } else if (v.is_object()) {
      kind = K::Object;
    }
    r.kind = static_cast<std::uint32_t>(kind);
    return r;
  }

  void fill_children(std::uint32_t at, const json& v) {
    if (!v.is_array() && !v.is_object()) return;
    const auto begin = static_cast<std::uint32_t>(values.size());
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::uint32_t key = v.is_object() ? L.w.intern(it.key()) : fmt::kNone;
      values.push_back(record(*it, key));
    }
    values[at].children_begin = begin;
    values[at].children_count = static_cast<std::uint32_t>(v.size());
    std::uint32_t i = begin;
    for (auto it = v.begin(); it != v.end(); ++it)
      fill_children(i++, *it);
  }

  std::uint32_t type(const std::optional<Type>& t) const { return L.type_id(t); }

  void fact(const TemplateFact& f) {
    fmt::TemplateFactRecord r{};
    r.op = static_cast<std::uint32_t>(f.op);
    r.path = L.w.intern(f.path);
    const bool other = f.op == fmt::FactOp::EqualsText || f.op == fmt::FactOp::Same;
    r.other = other ? L.w.intern(f.other) : fmt::kNone;
    r.type = type(f.type);
    r.type2 = type(f.type2);
    L.w.add(S::TemplateFacts, r);
  }

  void field(const TemplateField& f) {
    fmt::TemplateFieldRecord r{};
    r.name = L.w.intern(f.name);
    r.flags = (f.list ? fmt::kFieldList : 0u) | (f.required ? fmt::kFieldRequired : 0u);
    r.constant = value(f.constant);
    r.fallback = value(f.fallback);
    r.map = f.map.empty() ? fmt::kNone : map_index.at(f.map);
    r.accepts = type(f.accepts);
    r.sources_begin = L.w.count(S::TemplateSources);
    r.sources_count = static_cast<std::uint32_t>(f.sources.size());
    for (const TemplateSource& s : f.sources) {
      const bool group = s.conversion == fmt::Conversion::Group;
      L.w.add(S::TemplateSources, fmt::TemplateSourceRecord{
                                      L.w.intern(s.path), static_cast<std::uint32_t>(s.conversion),
                                      group ? group_index.at(s.group) : fmt::kNone, 0});
    }
    r.skips_begin = L.w.count(S::TemplateSkips);
    r.skips_count = static_cast<std::uint32_t>(f.skip.size());
    for (const Type& t : f.skip)
      L.w.add(S::TemplateSkips, L.type_id(t));
    L.w.add(S::TemplateFields, r);
  }

  void group(const TemplateGroup& g) {
    L.w.add(S::TemplateGroups,
            fmt::TemplateGroupRecord{L.w.intern(g.name), L.w.count(S::Templates),
                                     static_cast<std::uint32_t>(g.templates.size()), 0});
    for (const Template& t : g.templates) {
      fmt::TemplateRecord r{};
      r.for_type = type(t.for_type);
      r.facts_begin = L.w.count(S::TemplateFacts);
      r.facts_count = static_cast<std::uint32_t>(t.when.size());
      for (const TemplateFact& f : t.when)
        fact(f);
      r.fields_begin = L.w.count(S::TemplateFields);
      r.fields_count = static_cast<std::uint32_t>(t.fields.size());
      for (const TemplateField& f : t.fields)
        field(f);
      L.w.add(S::Templates, r);
    }
  }

  void map(const TemplateMap& m) {
    fmt::TemplateMapRecord r{};
    r.name = L.w.intern(m.name);
    r.entries_begin = L.w.count(S::TemplateMapEntries);
    r.entries_count = static_cast<std::uint32_t>(m.entries.size());
    r.fallback = value(m.fallback);
    for (const TemplateMapEntry& e : m.entries) {
      const std::uint32_t text = e.type ? fmt::kNone : L.w.intern(e.text);
      L.w.add(S::TemplateMapEntries,
              fmt::TemplateMapEntryRecord{type(e.type), text, value(e.value), 0});
    }
    L.w.add(S::TemplateMaps, r);
  }

  void run(const TemplateSet& set) {
    for (std::uint32_t i = 0; i < set.groups.size(); ++i)
      group_index.emplace(set.groups[i].name, i);
    for (std::uint32_t i = 0; i < set.maps.size(); ++i)
      map_index.emplace(set.maps[i].name, i);
    L.w.add(S::TemplateSets,
            fmt::TemplateSetRecord{fmt::kTemplatesVersion, L.w.intern(set.root_path),
                                   group_index.at(set.root_group), 0});
    for (const TemplateMap& m : set.maps)
      map(m);
    for (const TemplateGroup& g : set.groups)
      group(g);
    for (const fmt::TemplateValueRecord& v : values)
      L.w.add(S::TemplateValues, v);
  }
};

}  // namespace

void lower_templates(Lowering& L) {
  L.w.declare(S::TemplateSets, sizeof(fmt::TemplateSetRecord));
  L.w.declare(S::TemplateGroups, sizeof(fmt::TemplateGroupRecord));
  L.w.declare(S::Templates, sizeof(fmt::TemplateRecord));
  L.w.declare(S::TemplateFacts, sizeof(fmt::TemplateFactRecord));
  L.w.declare(S::TemplateFields, sizeof(fmt::TemplateFieldRecord));
  L.w.declare(S::TemplateSources, sizeof(fmt::TemplateSourceRecord));
  L.w.declare(S::TemplateSkips, sizeof(std::uint32_t));
  L.w.declare(S::TemplateMaps, sizeof(fmt::TemplateMapRecord));
  L.w.declare(S::TemplateMapEntries, sizeof(fmt::TemplateMapEntryRecord));
  L.w.declare(S::TemplateValues, sizeof(fmt::TemplateValueRecord));
  if (L.g.templates) TemplateLowering{L, {}, {}, {}}.run(*L.g.templates);
}

}  // namespace ecgc::lower
