#include "table_exercise.hpp"

#include <bit>
#include <string_view>

namespace construe::fuzz {
namespace {

namespace fmt = construe::format;
constexpr std::uint32_t kNone = fmt::kNone;

struct Digest {
  std::uint64_t h = 0xcbf29ce484222325u;
  void add(std::uint64_t v) { h = (h ^ v) * 0x100000001b3u; }
  // Length, first and last byte: reads both ends of every string.
  void add(std::string_view s) {
    add(s.size());
    if (!s.empty())
      add(static_cast<unsigned char>(s.front()) * 256u + static_cast<unsigned char>(s.back()));
  }
};

void type_ref(const Table& t, std::uint32_t id, Digest& d) {
  if (id == kNone) return;
  d.add(t.type_name(id));
  d.add(static_cast<std::uint64_t>(t.lattice_of(id)));
}

void feature_structure(const Table& t, std::uint32_t begin, std::uint32_t count, Digest& d) {
  auto nodes = t.nodes(begin, count);
  for (const fmt::NodeRecord& n : nodes) {
    type_ref(t, n.type, d);
    d.add(t.str(n.atom));
    d.add(n.flags);
    for (const fmt::ArcRecord& a : t.arcs(n)) {
      d.add(t.str(a.role));
      d.add(nodes[a.target].type);
    }
  }
}

// Every bit of a set over constructions names a construction.
void construction_set(const Table& t, std::span<const std::uint64_t> words, Digest& d) {
  for (std::size_t w = 0; w < words.size(); ++w) {
    for (std::uint64_t bits = words[w]; bits != 0; bits &= bits - 1) {
      auto c =
          static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      d.add(t.construction(c).flags);
    }
  }
}

void types(const Table& t, Digest& d) {
  for (std::uint32_t l = 0; l < fmt::kLatticeCount; ++l) {
    const fmt::LatticeRecord& lr = t.lattice(static_cast<fmt::Lattice>(l));
    d.add(lr.count);
    if (lr.count == 0) continue;
    std::optional<TypeId> found =
        t.find_type(static_cast<fmt::Lattice>(l), t.type_name(lr.first_type));
    d.add(found.value_or(kNone));
    const TypeId last = lr.first_type + lr.count - 1;
    for (TypeId id = lr.first_type; id <= last; ++id) {
      type_ref(t, id, d);
      d.add(t.subtype(id, lr.first_type) + 2 * t.comparable(id, last));
      for (std::uint32_t p : t.parents(id)) {
        type_ref(t, p, d);
        d.add(t.subtype(id, p));
      }
    }
  }
}

void schemas(const Table& t, Digest& d) {
  for (const fmt::SchemaRecord& s : t.schemas()) {
    type_ref(t, s.type, d);
    for (const fmt::RoleRecord& r : t.roles(s)) {
      d.add(t.str(r.name));
      type_ref(t, r.type, d);
      type_ref(t, r.declared_in, d);
    }
    for (std::uint32_t k : t.constraint_texts(s.constraints_begin, s.constraints_count))
      d.add(t.str(k));
  }
}

void constituent(const Table& t, const fmt::ConstructionRecord& r, const fmt::ConstituentRecord& k,
                 Digest& d) {
  d.add(t.str(k.name));
  type_ref(t, k.type, d);
  if (k.type != kNone) d.add(t.construction(t.construction_of(k.type)).flags);
  d.add(t.construction(k.construction).type);
  if (k.slot_node != kNone) d.add(t.nodes(r.nodes_begin, r.nodes_count)[k.slot_node].type);
  construction_set(t, t.fillers(k), d);
  construction_set(t, t.predictions(k), d);
  d.add(k.predecessors ^ k.meets_before);
}

void constructions(const Table& t, Digest& d) {
  for (ConstructionIndex c = 0; c < t.constructions().size(); ++c) {
    const fmt::ConstructionRecord& r = t.construction(c);
    d.add(t.construction_name(c));
    type_ref(t, r.constructional_type, d);
    type_ref(t, r.form_type, d);
    type_ref(t, r.meaning_type, d);
    d.add(t.str(r.orth));
    for (const fmt::ConstituentRecord& k : t.constituents(r))
      constituent(t, r, k, d);
    for (std::uint32_t q : t.projections(r)) {
      const fmt::ConstituentRecord& k = t.all_constituents()[q];
      d.add(t.construction(k.construction).constituents_count);
    }
    for (const fmt::RoleRecord& e : t.evokes(r)) {
      d.add(t.str(e.name));
      type_ref(t, e.type, d);
    }
    for (std::uint32_t k : t.constraint_texts(r.constraints_begin, r.constraints_count))
      d.add(t.str(k));
    feature_structure(t, r.nodes_begin, r.nodes_count, d);
    if (r.meaning_node != kNone) d.add(t.nodes(r.nodes_begin, r.nodes_count)[r.meaning_node].type);
  }
}

void entry(const Table& t, const fmt::LexEntryRecord& e, Digest& d) {
  d.add(t.construction_name(e.construction));
  if (e.token != kNone) d.add(t.str(t.tokens()[e.token].lemma));
  if (e.inflection != kNone) d.add(t.str(t.inflections()[e.inflection].key));
  feature_structure(t, e.nodes_begin, e.nodes_count, d);
  if (e.value_node != kNone) d.add(t.nodes(e.nodes_begin, e.nodes_count)[e.value_node].type);
}

void lexicon(const Table& t, Digest& d) {
  for (const fmt::OrthRecord& o : t.all_orths()) {
    for (const fmt::OrthRecord& same : t.orths(t.str(o.orth)))
      d.add(t.construction_name(same.construction));
  }
  for (const fmt::FormRecord& f : t.forms()) {
    const fmt::FormRecord* found = t.form(t.str(f.form));
    if (!found) continue;  // a damaged table may be unsorted: a miss, not a crash
    for (const fmt::AnalysisRecord& a : t.analyses(*found)) {
      d.add(t.str(a.lemma));
      d.add(t.str(t.inflections()[a.inflection].key));
      for (const fmt::LexEntryRecord& e : t.entries(t.str(a.lemma), a.inflection))
        entry(t, e, d);
    }
  }
  for (const fmt::LexEntryRecord& e : t.all_entries())
    entry(t, e, d);
  for (const fmt::TokenRecord& k : t.tokens()) {
    d.add(t.str(k.lemma));
    d.add(t.construction_name(k.parent));
    for (std::uint32_t s : t.constraint_texts(k.constraints_begin, k.constraints_count))
      d.add(t.str(s));
  }
  d.add(t.orths("").size() + t.orths("\xff\xff").size() + t.entries("", kNone).size());
  d.add(t.form("") != nullptr);
  d.add(t.form("\xff\xff") != nullptr);
}

void rest(const Table& t, Digest& d) {
  const fmt::ParametersRecord& p = t.parameters();
  for (std::uint32_t c : {p.root, p.unknown_word, p.general_type_cxn}) {
    if (c != kNone) d.add(t.construction_name(c));
  }
  for (std::uint32_t e : {p.number_singular, p.number_plural}) {
    if (e != kNone) entry(t, t.all_entries()[e], d);
  }
  d.add(t.str(p.grammar_name));
  for (const fmt::MappingRecord& m : t.mappings()) {
    d.add(t.str(m.ontology_name));
    d.add(t.str(m.application_name));
  }
  for (std::uint32_t s : t.examples())
    d.add(t.str(s));
  d.add(t.checksum() ^ t.source_hash() ^ t.size_bytes() ^ t.string_count());
}

void optional_type(const Table& t, std::uint32_t type, Digest& d) {
  if (type != kNone) d.add(t.type_name(type));
}

// As deep as the specializer reads a constant (it refuses deeper ones).
void value(const Table& t, std::uint32_t i, Digest& d, int depth = 0) {
  const fmt::TemplateValueRecord& v = t.template_values()[i];
  if (depth > 64) return;
  d.add(v.kind);
  d.add(v.bits);
  if (v.key != kNone) d.add(t.str(v.key));
  if (v.text != kNone) d.add(t.str(v.text));
  for (std::uint32_t c = v.children_begin; c < v.children_begin + v.children_count; ++c)
    value(t, c, d, depth + 1);
}

// Every template record through the indices it holds, as the specializer reads them.
void templates(const Table& t, Digest& d) {
  const fmt::TemplateSetRecord* set = t.template_set();
  if (!set) return;
  d.add(t.str(set->root_path));
  d.add(t.str(t.template_groups()[set->root_group].name));
  for (const fmt::TemplateGroupRecord& g : t.template_groups()) {
    d.add(t.str(g.name));
    for (const auto& r : t.templates().subspan(g.templates_begin, g.templates_count)) {
      optional_type(t, r.for_type, d);
      for (const auto& f : t.template_facts().subspan(r.facts_begin, r.facts_count)) {
        d.add(t.str(f.path));
        if (f.other != kNone) d.add(t.str(f.other));
        optional_type(t, f.type, d);
        optional_type(t, f.type2, d);
      }
    }
  }
  for (const fmt::TemplateFieldRecord& f : t.template_fields()) {
    d.add(t.str(f.name));
    for (std::uint32_t v : {f.constant, f.fallback}) {
      if (v != kNone) value(t, v, d);
    }
    if (f.map != kNone) d.add(t.str(t.template_maps()[f.map].name));
    optional_type(t, f.accepts, d);
    for (const auto& s : t.template_sources().subspan(f.sources_begin, f.sources_count)) {
      d.add(t.str(s.path));
      if (s.group != kNone) d.add(t.str(t.template_groups()[s.group].name));
    }
    for (std::uint32_t type : t.template_skips().subspan(f.skips_begin, f.skips_count))
      d.add(t.type_name(type));
  }
  for (const fmt::TemplateMapRecord& m : t.template_maps()) {
    if (m.fallback != kNone) value(t, m.fallback, d);
    for (const auto& e : t.template_map_entries().subspan(m.entries_begin, m.entries_count)) {
      optional_type(t, e.type, d);
      if (e.text != kNone) d.add(t.str(e.text));
      value(t, e.value, d);
    }
  }
}

}  // namespace

std::uint64_t exercise_table(const Table& t) {
  Digest d;
  types(t, d);
  schemas(t, d);
  constructions(t, d);
  lexicon(t, d);
  rest(t, d);
  templates(t, d);
  return d.h;
}

}  // namespace construe::fuzz
