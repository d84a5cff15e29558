// Validation of a table before anything reads it: header, directory, checksum, then every
// offset, count and index in every section, so that the accessors can trust them.
#include <cmath>
#include <cstring>
#include <string>
#include <xxhash.h>

#include "table/table.hpp"

namespace construe {

namespace {

constexpr std::uint32_t kNone = format::kNone;
using S = format::SectionId;

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

struct TableValidator {
  Table& t;
  std::span<const std::byte> bytes;
  std::span<const format::SectionEntry> directory;
  std::string error;

  bool fail(std::string message) {
    if (error.empty()) error = std::move(message);
    return false;
  }

  bool header() {
    if (bytes.size() < sizeof(format::Header)) {
      return fail("not a construction table: " + std::to_string(bytes.size()) +
                  " bytes is shorter than the table header");
    }
    format::Header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    if (h.magic != format::kMagic) return fail("not a construction table (wrong magic bytes)");
    if (h.format_version != format::kFormatVersion) {
      return fail("table was built by format " + std::to_string(h.format_version) +
                  ", this runtime reads format " + std::to_string(format::kFormatVersion) +
                  "; rebuild it with ecgc build");
    }
    if (h.header_size != sizeof(format::Header)) return fail("table header has the wrong size");
    if (h.file_size != bytes.size()) {
      return fail(h.file_size > bytes.size()
                      ? "table is truncated: " + std::to_string(bytes.size()) + " of " +
                            std::to_string(h.file_size) + " bytes"
                      : "table has " + std::to_string(bytes.size() - h.file_size) +
                            " bytes of trailing garbage");
    }
    if (h.file_size > format::kMaxFileSize) return fail("table is larger than any table can be");
    if (h.section_count != format::kSectionCount) {
      return fail("table has " + std::to_string(h.section_count) + " sections, expected " +
                  std::to_string(format::kSectionCount));
    }
    std::uint64_t sum = XXH3_64bits(bytes.data() + sizeof h, bytes.size() - sizeof h);
    if (sum != h.checksum) {
      return fail("checksum mismatch (stored " + hex(h.checksum) + ", computed " + hex(sum) +
                  "): the file is corrupted; rebuild it with ecgc build");
    }
    directory = {reinterpret_cast<const format::SectionEntry*>(bytes.data() + sizeof h),
                 format::kSectionCount};
    return true;
  }

  template <class T>
  bool section(S id, std::size_t record_size, std::span<const T>& out) {
    const format::SectionEntry& e = directory[static_cast<std::size_t>(id) - 1];
    std::string name(section_name(id));
    if (e.id != static_cast<std::uint32_t>(id)) return fail("section directory is out of order at '" + name + "'");
    if (e.record_size != record_size) {
      return fail("section '" + name + "' has records of " + std::to_string(e.record_size) +
                  " bytes, expected " + std::to_string(record_size));
    }
    std::uint64_t directory_end = sizeof(format::Header) + format::kSectionCount * sizeof(format::SectionEntry);
    if (e.offset % format::kAlignment != 0 || e.offset < directory_end || e.offset > bytes.size()) {
      return fail("section '" + name + "' starts at a bad offset");
    }
    if (e.count > (bytes.size() - e.offset) / record_size) {
      return fail("table is truncated at section '" + name + "'");
    }
    out = {reinterpret_cast<const T*>(bytes.data() + e.offset), static_cast<std::size_t>(e.count)};
    return true;
  }

  bool sections() {
    std::span<const std::byte> raw;
    return section(S::StringRefs, sizeof(format::StringRef), t.string_refs_) &&
           section(S::StringBytes, 1, t.string_bytes_) &&
           section(S::Lattices, sizeof(format::LatticeRecord), t.lattices_) &&
           section(S::Types, sizeof(format::TypeRecord), t.types_) &&
           section(S::TypeParents, 4, t.type_parents_) &&
           section(S::Ancestors, 8, t.ancestors_) &&
           section(S::Schemas, sizeof(format::SchemaRecord), t.schemas_) &&
           section(S::Roles, sizeof(format::RoleRecord), t.roles_) &&
           section(S::Constructions, sizeof(format::ConstructionRecord), t.constructions_) &&
           section(S::Constituents, sizeof(format::ConstituentRecord), t.constituents_) &&
           section(S::Nodes, sizeof(format::NodeRecord), t.nodes_) &&
           section(S::Arcs, sizeof(format::ArcRecord), t.arcs_) &&
           section(S::Fillers, 8, t.fillers_) &&
           section(S::Projections, 4, t.projections_) &&
           section(S::Predictions, 8, t.predictions_) &&
           section(S::Orths, sizeof(format::OrthRecord), t.orths_) &&
           section(S::Forms, sizeof(format::FormRecord), t.forms_) &&
           section(S::Analyses, sizeof(format::AnalysisRecord), t.analyses_) &&
           section(S::Inflections, sizeof(format::InflectionRecord), t.inflections_) &&
           section(S::LexEntries, sizeof(format::LexEntryRecord), t.lex_entries_) &&
           section(S::Tokens, sizeof(format::TokenRecord), t.tokens_) &&
           section(S::ConstraintText, 4, t.constraint_text_) &&
           section(S::Parameters, sizeof(format::ParametersRecord), t.parameters_) &&
           section(S::Mappings, sizeof(format::MappingRecord), t.mappings_) &&
           section(S::Examples, 4, t.examples_) && section(S::Templates, 1, raw) &&
           (t.templates_ = raw, true);
  }

  // ---- content checks ---------------------------------------------------------------------

  bool range(std::uint64_t begin, std::uint64_t count, std::size_t size, const char* what) {
    if (begin > size || count > size - begin) return fail(std::string("bad range of ") + what);
    return true;
  }
  bool string_id(std::uint32_t id, const char* what) {
    if (id >= t.string_refs_.size()) return fail(std::string("bad string index in ") + what);
    return true;
  }
  bool optional_string(std::uint32_t id, const char* what) { return id == kNone || string_id(id, what); }
  bool type_id(std::uint32_t id, const char* what) {
    if (id >= t.types_.size()) return fail(std::string("bad type index in ") + what);
    return true;
  }
  bool optional_type(std::uint32_t id, const char* what) { return id == kNone || type_id(id, what); }
  bool in_lattice(std::uint32_t id, format::Lattice l, const char* what) {
    const format::LatticeRecord& lr = t.lattices_[static_cast<std::size_t>(l)];
    if (id < lr.first_type || id - lr.first_type >= lr.count) {
      return fail(std::string("type of the wrong lattice in ") + what);
    }
    return true;
  }

  bool strings() {
    for (const format::StringRef& r : t.string_refs_) {
      if (!range(r.offset, r.length, t.string_bytes_.size(), "string bytes")) return false;
    }
    return true;
  }

  bool lattices() {
    if (t.lattices_.size() != format::kLatticeCount) return fail("the table must describe 5 lattices");
    std::uint64_t next = 0;
    for (const format::LatticeRecord& l : t.lattices_) {
      if (l.first_type != next) return fail("lattice type ranges are not contiguous");
      next += l.count;
      if (l.words_per_set != (l.count + 63) / 64) return fail("bad ancestor set size");
      if (!range(l.ancestors_begin, std::uint64_t{l.count} * l.words_per_set, t.ancestors_.size(),
                 "ancestor sets")) {
        return false;
      }
    }
    if (next != t.types_.size()) return fail("lattices do not cover all types");
    for (std::uint32_t i = 0; i < t.types_.size(); ++i) {
      const format::TypeRecord& r = t.types_[i];
      if (r.lattice >= format::kLatticeCount) return fail("bad lattice of a type");
      if (!in_lattice(i, static_cast<format::Lattice>(r.lattice), "types")) return false;
      if (!string_id(r.name, "types") ||
          !range(r.parents_begin, r.parents_count, t.type_parents_.size(), "type parents")) {
        return false;
      }
      for (std::uint32_t k = 0; k < r.parents_count; ++k) {
        if (!in_lattice(t.type_parents_[r.parents_begin + k], static_cast<format::Lattice>(r.lattice),
                        "type parents")) {
          return false;
        }
      }
    }
    return true;
  }

  bool roles(std::uint32_t begin, std::uint32_t count) {
    if (!range(begin, count, t.roles_.size(), "roles")) return false;
    for (std::uint32_t i = begin; i < begin + count; ++i) {
      const format::RoleRecord& r = t.roles_[i];
      if (!string_id(r.name, "roles") || !optional_type(r.type, "roles") ||
          !optional_type(r.declared_in, "roles")) {
        return false;
      }
      if (r.kind > static_cast<std::uint32_t>(format::RoleKind::Discourse)) return fail("bad role kind");
    }
    return true;
  }

  bool texts(std::uint32_t begin, std::uint32_t count) {
    if (!range(begin, count, t.constraint_text_.size(), "constraint texts")) return false;
    for (std::uint32_t i = begin; i < begin + count; ++i) {
      if (!string_id(t.constraint_text_[i], "constraint texts")) return false;
    }
    return true;
  }

  // The nodes of one feature structure: every reference stays inside it.
  bool instance(std::uint32_t begin, std::uint32_t count) {
    if (!range(begin, count, t.nodes_.size(), "feature-structure nodes")) return false;
    for (std::uint32_t i = begin; i < begin + count; ++i) {
      const format::NodeRecord& n = t.nodes_[i];
      if (!optional_type(n.type, "nodes") || !optional_string(n.atom, "nodes") ||
          !range(n.arcs_begin, n.arcs_count, t.arcs_.size(), "feature-structure arcs")) {
        return false;
      }
      for (std::uint32_t a = n.arcs_begin; a < n.arcs_begin + n.arcs_count; ++a) {
        const format::ArcRecord& arc = t.arcs_[a];
        if (!string_id(arc.role, "arcs")) return false;
        if (arc.target >= count) return fail("feature-structure arc leaves its structure");
        if (a > n.arcs_begin && t.arcs_[a - 1].role >= arc.role) return fail("arcs are not sorted");
      }
    }
    return true;
  }

  bool schemas() {
    for (const format::SchemaRecord& s : t.schemas_) {
      if (!type_id(s.type, "schemas") || !in_lattice(s.type, format::Lattice::Schema, "schemas") ||
          !roles(s.roles_begin, s.roles_count) || !texts(s.constraints_begin, s.constraints_count)) {
        return false;
      }
    }
    return true;
  }

  bool constructions() {
    const format::LatticeRecord& cl = t.lattices_[static_cast<std::size_t>(format::Lattice::Construction)];
    if (t.constructions_.size() != cl.count) return fail("one construction record per construction type");
    std::size_t words = t.construction_words();
    for (std::uint32_t c = 0; c < t.constructions_.size(); ++c) {
      const format::ConstructionRecord& r = t.constructions_[c];
      if (r.type != cl.first_type + c) return fail("construction records out of order");
      if (!optional_type(r.constructional_type, "constructions") ||
          !optional_type(r.form_type, "constructions") || !optional_type(r.meaning_type, "constructions") ||
          !optional_string(r.orth, "constructions") || !instance(r.nodes_begin, r.nodes_count) ||
          !roles(r.evokes_begin, r.evokes_count) || !texts(r.constraints_begin, r.constraints_count) ||
          !range(r.constituents_begin, r.constituents_count, t.constituents_.size(), "constituents") ||
          !range(r.projections_begin, r.projections_count, t.projections_.size(), "projections")) {
        return false;
      }
      if (r.constituents_count > format::kMaxConstituents) return fail("too many constituents");
      if (r.meaning_node != kNone && r.meaning_node >= r.nodes_count) return fail("bad meaning node");
      for (std::uint32_t p = r.projections_begin; p < r.projections_begin + r.projections_count; ++p) {
        if (t.projections_[p] >= t.constituents_.size()) return fail("bad projection");
      }
      for (std::uint32_t k = r.constituents_begin; k < r.constituents_begin + r.constituents_count; ++k) {
        const format::ConstituentRecord& x = t.constituents_[k];
        if (x.construction != c) return fail("constituent owned by another construction");
        if (!string_id(x.name, "constituents") || !optional_type(x.type, "constituents") ||
            !range(x.fillers_begin, words, t.fillers_.size(), "fillers") ||
            !range(x.predictions_begin, words, t.predictions_.size(), "predictions")) {
          return false;
        }
        if (x.type != kNone && !in_lattice(x.type, format::Lattice::Construction, "constituents")) return false;
        if (x.slot_node != kNone && x.slot_node >= r.nodes_count) return fail("bad constituent slot");
        std::uint64_t allowed = r.constituents_count == 64 ? ~std::uint64_t{0}
                                                           : (std::uint64_t{1} << r.constituents_count) - 1;
        if ((x.predecessors & ~allowed) != 0 || (x.meets_before & ~allowed) != 0) {
          return fail("constituent order refers to missing constituents");
        }
        if (std::isnan(x.local_cost) || std::isnan(x.omit_cost) || std::isnan(x.expansion_cost)) {
          return fail("constituent costs are not numbers");
        }
      }
    }
    return true;
  }

  bool lexicon() {
    const std::size_t nc = t.constructions_.size();
    for (const format::OrthRecord& o : t.orths_) {
      if (!string_id(o.orth, "orths") || o.construction >= nc) return fail("bad orth record");
    }
    for (const format::InflectionRecord& i : t.inflections_) {
      if (!string_id(i.key, "inflections")) return false;
    }
    for (const format::FormRecord& f : t.forms_) {
      if (!string_id(f.form, "word forms") ||
          !range(f.analyses_begin, f.analyses_count, t.analyses_.size(), "word-form analyses")) {
        return false;
      }
    }
    for (const format::AnalysisRecord& a : t.analyses_) {
      if (!string_id(a.lemma, "analyses") || a.inflection >= t.inflections_.size()) {
        return fail("bad word-form analysis");
      }
    }
    for (const format::TokenRecord& k : t.tokens_) {
      if (!string_id(k.lemma, "tokens") || k.parent >= nc || !texts(k.constraints_begin, k.constraints_count)) {
        return fail("bad token record");
      }
    }
    for (const format::LexEntryRecord& e : t.lex_entries_) {
      if (!string_id(e.lemma, "lexical entries") || e.construction >= nc ||
          (e.inflection != kNone && e.inflection >= t.inflections_.size()) ||
          (e.token != kNone && e.token >= t.tokens_.size()) || !instance(e.nodes_begin, e.nodes_count) ||
          (e.value_node != kNone && e.value_node >= e.nodes_count) || e.nodes_count == 0) {
        return fail("bad lexical entry");
      }
    }
    return true;
  }

  bool rest() {
    if (t.parameters_.size() != 1) return fail("the table must hold one parameter record");
    const format::ParametersRecord& p = t.parameters_[0];
    const std::size_t nc = t.constructions_.size(), ne = t.lex_entries_.size();
    if ((p.root != kNone && p.root >= nc) || (p.unknown_word != kNone && p.unknown_word >= nc) ||
        (p.general_type_cxn != kNone && p.general_type_cxn >= nc) ||
        (p.number_singular != kNone && p.number_singular >= ne) ||
        (p.number_plural != kNone && p.number_plural >= ne) || !string_id(p.grammar_name, "parameters")) {
      return fail("bad parameter record");
    }
    if (p.beam_size < 1 || p.num_analyses < 1 || std::isnan(p.multi_root_penalty)) {
      return fail("bad analyzer parameters");
    }
    for (const format::MappingRecord& m : t.mappings_) {
      if (!string_id(m.ontology_name, "mappings") || !string_id(m.application_name, "mappings")) return false;
    }
    for (std::uint32_t s : t.examples_) {
      if (!string_id(s, "example sentences")) return false;
    }
    for (std::uint32_t s : t.constraint_text_) {
      if (!string_id(s, "constraint texts")) return false;
    }
    return true;
  }

  bool run() {
    return header() && sections() && strings() && lattices() && schemas() && constructions() &&
           lexicon() && rest();
  }
};

Result<Table, Error> Table::validate(std::shared_ptr<const Storage> storage,
                                     std::span<const std::byte> bytes) {
  Table t;
  t.storage_ = std::move(storage);
  t.bytes_ = bytes;
  TableValidator v{t, t.bytes_, {}, {}};
  if (!v.run()) return Error{v.error};
  return t;
}

}  // namespace construe
