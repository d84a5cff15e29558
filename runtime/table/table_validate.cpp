// Validation of a table before anything reads it: header, directory, checksum, then every
// offset, count and index in every section, so that the accessors can trust them.
//
// Speed matters (an open should take well under a millisecond for compRobots), so each
// section is checked in one tight pass that folds its conditions into a flag, without a
// branch or a call per record; the message names the section and what is wrong with it.
// Every pass is linear in the size of the table: lists that a record owns by relative index
// (a construction's constituents, a feature structure's nodes, a node's arcs, a type's
// parents) must not overlap (docs/table-format.md, "Validation"), so nothing is checked
// twice, and lists of independent records (roles, constraint texts, analyses) are checked
// once as a whole, their owners only for the range.
#include <xxhash.h>
#include <cmath>
#include <cstring>
#include <string>
#if defined(__x86_64__) && __has_include(<xxh_x86dispatch.h>)
#define XXH_DISPATCH_DISABLE_REPLACE 1
#include <xxh_x86dispatch.h>
#define CONSTRUE_XXH3_DISPATCH 1
#endif

#include "construe/outcome_kinds.hpp"
#include "construe/table/table.hpp"

// The checks fold conditions with `&` on purpose: no short-circuit, so no branch per
// condition in the per-record loops.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wbitwise-instead-of-logical"
#endif

namespace construe {

namespace {

constexpr std::uint32_t kNone = format::kNone;
using S = format::SectionId;
using u64 = std::uint64_t;

std::string hex(u64 v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// [begin, begin + count) lies inside a list of `size` records. The fields are u32, so the
// sum cannot overflow a u64.
inline bool within(std::uint32_t begin, std::uint32_t count, u64 size) {
  return u64{begin} + count <= size;
}
// An index into a list of `size` records, or kNone.
inline bool optional_index(std::uint32_t id, u64 size) {
  return id < size || id == kNone;
}

constexpr u64 kDirectoryEnd =
    sizeof(format::Header) + u64{format::kSectionCount} * sizeof(format::SectionEntry);

}  // namespace

// libxxhash's dispatcher picks the widest vector unit at run time (AVX2 hashes about twice
// as fast as the SSE2 baseline the library is compiled for); the hash is the same.
std::uint64_t table_checksum(std::span<const std::byte> bytes) {
  if (bytes.size() < sizeof(format::Header)) return 0;
  const std::byte* p = bytes.data() + format::kChecksumBodyStart;
  const std::size_t n = bytes.size() - format::kChecksumBodyStart;
  const XXH64_hash_t seed = XXH3_64bits(bytes.data(), format::kChecksumSeedBytes);
#ifdef CONSTRUE_XXH3_DISPATCH
  return XXH3_64bits_withSeed_dispatch(p, n, seed);
#else
  return XXH3_64bits_withSeed(p, n, seed);
#endif
}

struct TableValidator {
  TableValidator(Table& table, std::span<const std::byte> b) : t(table), bytes(b) {}
  Table& t;
  std::span<const std::byte> bytes;
  std::span<const format::SectionEntry> directory;
  std::string error;
  u64 strings = 0, types = 0;  // counts every pass compares against

  bool fail(std::string message) {
    if (error.empty()) error = std::move(message);
    return false;
  }
  // One check of one section: `ok` folds every record's conditions.
  bool check(bool ok, S id, const char* what) {
    if (ok) return true;
    return fail("table section '" + std::string(section_name(id)) + "' is invalid: " + what);
  }

  // ---- header, directory, checksum ----------------------------------------------------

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
    if (h.section_count != format::kSectionCount) {
      return fail("table has " + std::to_string(h.section_count) + " sections, expected " +
                  std::to_string(format::kSectionCount));
    }
    if (h.file_size > format::kMaxFileSize) return fail("table is larger than any table can be");
    if (h.file_size > bytes.size()) return fail(truncation(h.file_size));
    if (h.file_size < bytes.size()) {
      return fail("table has " + std::to_string(bytes.size() - h.file_size) +
                  " bytes of trailing garbage after its end at byte " +
                  std::to_string(h.file_size));
    }
    if (h.file_size < kDirectoryEnd) return fail("table is too short for its section directory");
    u64 sum = table_checksum(bytes);
    if (sum != h.checksum) {
      return fail("checksum mismatch (stored " + hex(h.checksum) + ", computed " + hex(sum) +
                  "): the file is corrupted; rebuild it with ecgc build");
    }
    directory = {reinterpret_cast<const format::SectionEntry*>(bytes.data() + sizeof h),
                 format::kSectionCount};
    return true;
  }

  // The file is shorter than its header says: name the first section that does not fit,
  // reading the directory only as far as it is there (nothing else is trusted yet).
  std::string truncation(u64 expected) const {
    std::string tail =
        " (" + std::to_string(bytes.size()) + " of " + std::to_string(expected) + " bytes)";
    if (bytes.size() < kDirectoryEnd) return "table is truncated in its section directory" + tail;
    for (std::uint32_t i = 0; i < format::kSectionCount; ++i) {
      format::SectionEntry e;
      std::memcpy(&e, bytes.data() + sizeof(format::Header) + i * sizeof e, sizeof e);
      bool fits = e.offset <= bytes.size() && e.record_size != 0 &&
                  e.count <= (bytes.size() - e.offset) / e.record_size;
      if (!fits) {
        return "table is truncated at section '" +
               std::string(section_name(static_cast<S>(i + 1))) + "'" + tail;
      }
    }
    return "table is truncated after its last section" + tail;
  }

  template <class T>
  bool section(S id, std::size_t record_size, std::span<const T>& out) {
    const format::SectionEntry& e = directory[static_cast<std::size_t>(id) - 1];
    if (e.id != static_cast<std::uint32_t>(id)) {
      return fail("table section directory is out of order at '" + std::string(section_name(id)) +
                  "'");
    }
    if (e.record_size != record_size) {
      return fail("table section '" + std::string(section_name(id)) + "' has records of " +
                  std::to_string(e.record_size) + " bytes, expected " +
                  std::to_string(record_size));
    }
    if (e.offset % format::kAlignment != 0 || e.offset < kDirectoryEnd || e.offset > bytes.size()) {
      return fail("table section '" + std::string(section_name(id)) + "' starts at a bad offset");
    }
    if (e.count > (bytes.size() - e.offset) / record_size) {
      return fail("table section '" + std::string(section_name(id)) +
                  "' runs past the end of the file");
    }
    out = {reinterpret_cast<const T*>(bytes.data() + e.offset), static_cast<std::size_t>(e.count)};
    return true;
  }

  bool sections() {
    bool ok =
        section(S::StringRefs, sizeof(format::StringRef), t.string_refs_) &&
        section(S::StringBytes, 1, t.string_bytes_) &&
        section(S::Lattices, sizeof(format::LatticeRecord), t.lattices_) &&
        section(S::Types, sizeof(format::TypeRecord), t.types_) &&
        section(S::TypeParents, 4, t.type_parents_) && section(S::Ancestors, 8, t.ancestors_) &&
        section(S::Schemas, sizeof(format::SchemaRecord), t.schemas_) &&
        section(S::Roles, sizeof(format::RoleRecord), t.roles_) &&
        section(S::Constructions, sizeof(format::ConstructionRecord), t.constructions_) &&
        section(S::Constituents, sizeof(format::ConstituentRecord), t.constituents_) &&
        section(S::Nodes, sizeof(format::NodeRecord), t.nodes_) &&
        section(S::Arcs, sizeof(format::ArcRecord), t.arcs_) &&
        section(S::Fillers, 8, t.fillers_) && section(S::Projections, 4, t.projections_) &&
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
        section(S::Examples, 4, t.examples_) &&
        section(S::Templates, sizeof(format::TemplateRecord), t.templates_) &&
        section(S::Replies, sizeof(format::ReplyRecord), t.replies_) &&
        section(S::TemplateSets, sizeof(format::TemplateSetRecord), t.template_sets_) &&
        section(S::TemplateGroups, sizeof(format::TemplateGroupRecord), t.template_groups_) &&
        section(S::TemplateFacts, sizeof(format::TemplateFactRecord), t.template_facts_) &&
        section(S::TemplateFields, sizeof(format::TemplateFieldRecord), t.template_fields_) &&
        section(S::TemplateSources, sizeof(format::TemplateSourceRecord), t.template_sources_) &&
        section(S::TemplateSkips, 4, t.template_skips_) &&
        section(S::TemplateMaps, sizeof(format::TemplateMapRecord), t.template_maps_) &&
        section(S::TemplateMapEntries, sizeof(format::TemplateMapEntryRecord),
                t.template_map_entries_) &&
        section(S::TemplateValues, sizeof(format::TemplateValueRecord), t.template_values_);
    strings = t.string_refs_.size();
    types = t.types_.size();
    return ok;
  }

  // ---- strings and types ----------------------------------------------------------------

  bool string_refs() {
    const u64 n = t.string_bytes_.size();
    bool ok = true;
    for (const format::StringRef& r : t.string_refs_)
      ok &= within(r.offset, r.length, n);
    return check(ok, S::StringRefs, "a string lies outside the string bytes");
  }

  // Every list of string ids that is checked as a whole.
  bool string_lists() {
    bool texts = true, examples = true, mappings = true, inflections = true;
    for (std::uint32_t s : t.constraint_text_)
      texts &= s < strings;
    for (std::uint32_t s : t.examples_)
      examples &= s < strings;
    for (const format::MappingRecord& m : t.mappings_) {
      mappings &= (m.ontology_name < strings) & (m.application_name < strings);
    }
    for (const format::InflectionRecord& i : t.inflections_)
      inflections &= i.key < strings;
    return check(texts, S::ConstraintText, "a bad string index") &&
           check(examples, S::Examples, "a bad string index") && replies() &&
           check(mappings, S::Mappings, "a bad string index") &&
           check(inflections, S::Inflections, "a bad string index");
  }

  // Reply entries: a known class, a known outcome kind for a wording, strings elsewhere.
  bool replies() {
    bool classes = true, keys = true, texts = true;
    for (const format::ReplyRecord& r : t.replies_) {
      classes &= r.entry_class < outcome::kEntryClasses.size();
      keys &= r.entry_class == 0 ? r.key < outcome::kKindCount : r.key < strings;
      texts &= (r.features < strings) & (r.text < strings);
    }
    return check(classes, S::Replies, "an unknown entry class") &&
           check(keys, S::Replies, "an unknown outcome kind or a bad string index") &&
           check(texts, S::Replies, "a bad string index");
  }

  bool lattices() {
    if (!check(t.lattices_.size() == format::kLatticeCount, S::Lattices,
               "there must be 5 lattices")) {
      return false;
    }
    u64 next = 0;
    bool ok = true;
    for (const format::LatticeRecord& l : t.lattices_) {
      ok &= l.first_type == next && l.words_per_set == (u64{l.count} + 63) / 64 &&
            u64{l.ancestors_begin} + u64{l.count} * l.words_per_set <= t.ancestors_.size();
      next += l.count;
    }
    return check(ok, S::Lattices, "bad type range or ancestor sets") &&
           check(next == types, S::Lattices, "the lattices do not cover all types");
  }

  // A type's lattice is the one whose range holds it; its parents are in the same lattice;
  // the parent lists of successive types do not overlap.
  bool type_records() {
    const u64 np = t.type_parents_.size();
    bool ok = true, parents = true;
    u64 parents_end = 0;
    for (std::uint32_t l = 0; l < format::kLatticeCount; ++l) {
      const format::LatticeRecord& lr = t.lattices_[l];
      const std::uint32_t lo = lr.first_type, hi = lr.first_type + lr.count;
      for (std::uint32_t i = lo; i < hi; ++i) {
        const format::TypeRecord& r = t.types_[i];
        bool range = within(r.parents_begin, r.parents_count, np) &&
                     (r.parents_count == 0 || r.parents_begin >= parents_end);
        ok &= (r.lattice == l) & (r.name < strings) & range;
        if (!range) break;
        if (r.parents_count != 0) parents_end = u64{r.parents_begin} + r.parents_count;
        for (std::uint32_t p : t.type_parents_.subspan(r.parents_begin, r.parents_count)) {
          parents &= (p >= lo) & (p < hi);
        }
      }
    }
    return check(ok, S::Types, "a bad name, lattice or parent list") &&
           check(parents, S::TypeParents, "a parent outside its type's lattice");
  }

  // ---- schemas and roles ----------------------------------------------------------------

  bool roles() {
    bool ok = true;
    for (const format::RoleRecord& r : t.roles_) {
      ok &= (r.name < strings) & optional_index(r.type, types) &
            (r.kind <= static_cast<std::uint32_t>(format::RoleKind::Discourse)) &
            optional_index(r.declared_in, types);
    }
    return check(ok, S::Roles, "a bad name, type, kind or declaring type");
  }

  bool schemas() {
    const format::LatticeRecord& sl =
        t.lattices_[static_cast<std::size_t>(format::Lattice::Schema)];
    if (!check(t.schemas_.size() == sl.count, S::Schemas,
               "one record per schema type is required")) {
      return false;
    }
    const u64 nr = t.roles_.size(), nt = t.constraint_text_.size();
    bool ok = true;
    for (std::uint32_t i = 0; i < t.schemas_.size(); ++i) {
      const format::SchemaRecord& s = t.schemas_[i];
      ok &= (s.type == sl.first_type + i) & within(s.roles_begin, s.roles_count, nr) &
            within(s.constraints_begin, s.constraints_count, nt);
    }
    return check(ok, S::Schemas, "a record out of order or with a bad role or constraint range");
  }

  // ---- feature structures ---------------------------------------------------------------

  // Every node on its own: its type, atom and arc list; arcs sorted by role within a node;
  // the arc lists of successive nodes do not overlap.
  bool nodes() {
    const u64 na = t.arcs_.size();
    bool ok = true, sorted = true, arcs = true;
    u64 arcs_end = 0;
    for (const format::NodeRecord& n : t.nodes_) {
      bool range =
          within(n.arcs_begin, n.arcs_count, na) && (n.arcs_count == 0 || n.arcs_begin >= arcs_end);
      ok &= optional_index(n.type, types) & optional_index(n.atom, strings) & range &
            ((n.flags & ~(format::kNegated | format::kUnidirectional)) == 0);
      if (!range) break;
      if (n.arcs_count == 0) continue;
      arcs_end = u64{n.arcs_begin} + n.arcs_count;
      for (std::uint32_t a = n.arcs_begin + 1; a < arcs_end; ++a) {
        sorted &= t.arcs_[a - 1].role < t.arcs_[a].role;
      }
    }
    for (const format::ArcRecord& a : t.arcs_)
      arcs &= a.role < strings;
    return check(ok, S::Nodes, "a bad type, atom, flags or arc list") &&
           check(sorted, S::Arcs, "the arcs of a node are not sorted by role") &&
           check(arcs, S::Arcs, "a bad role name");
  }

  // The feature structures of constructions, then of lexical entries, in that order, do not
  // overlap, and every arc of one stays inside it. Runs after nodes().
  u64 instances_end = 0;
  bool instance(std::uint32_t begin, std::uint32_t count, bool& ok) {
    if (count == 0) return true;
    if (!within(begin, count, t.nodes_.size()) || begin < instances_end) return ok = false;
    instances_end = u64{begin} + count;
    for (const format::NodeRecord& n : t.nodes_.subspan(begin, count)) {
      for (const format::ArcRecord& a : t.arcs_.subspan(n.arcs_begin, n.arcs_count)) {
        ok &= a.target < count;
      }
    }
    return true;
  }

  // ---- constructions and constituents ---------------------------------------------------

  bool constituent(const format::ConstituentRecord& x, std::uint32_t c,
                   const format::ConstructionRecord& r) {
    const format::LatticeRecord& cl =
        t.lattices_[static_cast<std::size_t>(format::Lattice::Construction)];
    const u64 words = t.construction_words();
    const u64 allowed = r.constituents_count == 64 ? ~u64{0} : (u64{1} << r.constituents_count) - 1;
    bool ok = (x.construction == c) & (x.name < strings) &
              (x.type == kNone || (x.type >= cl.first_type && x.type - cl.first_type < cl.count)) &
              (x.slot_node == kNone || x.slot_node < r.nodes_count) &
              (u64{x.fillers_begin} + words <= t.fillers_.size()) &
              (u64{x.predictions_begin} + words <= t.predictions_.size()) &
              ((x.predecessors & ~allowed) == 0) & ((x.meets_before & ~allowed) == 0) &
              !std::isnan(x.local_cost) & !std::isnan(x.omit_cost) & !std::isnan(x.expansion_cost);
    if (!ok || words == 0) return ok;
    // Bits past the last construction are zero, so a reader may walk a set's bits.
    const std::uint32_t tail = static_cast<std::uint32_t>(t.constructions_.size() % 64);
    const u64 spare = tail == 0 ? 0 : ~((u64{1} << tail) - 1);
    return ((t.fillers_[x.fillers_begin + words - 1] & spare) == 0) &
           ((t.predictions_[x.predictions_begin + words - 1] & spare) == 0);
  }

  bool constructions() {
    const format::LatticeRecord& cl =
        t.lattices_[static_cast<std::size_t>(format::Lattice::Construction)];
    if (!check(t.constructions_.size() == cl.count, S::Constructions,
               "one record per construction type is required")) {
      return false;
    }
    const u64 nr = t.roles_.size(), nt = t.constraint_text_.size(), np = t.projections_.size();
    bool ok = true, nodes = true, constituents = true;
    u64 next_constituent = 0;  // a construction's constituents follow the previous one's
    for (std::uint32_t c = 0; c < t.constructions_.size(); ++c) {
      const format::ConstructionRecord& r = t.constructions_[c];
      ok &= (r.type == cl.first_type + c) & optional_index(r.constructional_type, types) &
            optional_index(r.form_type, types) & optional_index(r.meaning_type, types) &
            optional_index(r.orth, strings) & within(r.evokes_begin, r.evokes_count, nr) &
            within(r.constraints_begin, r.constraints_count, nt) &
            within(r.projections_begin, r.projections_count, np) &
            (r.meaning_node == kNone || r.meaning_node < r.nodes_count) &
            (r.constituents_count <= format::kMaxConstituents) &
            (r.constituents_begin == next_constituent) &
            within(r.constituents_begin, r.constituents_count, t.constituents_.size());
      if (!ok) break;
      next_constituent += r.constituents_count;
      instance(r.nodes_begin, r.nodes_count, nodes);
      for (const format::ConstituentRecord& x : t.constituents(r))
        constituents &= constituent(x, c, r);
    }
    bool projections = true;
    for (std::uint32_t p : t.projections_)
      projections &= p < t.constituents_.size();
    return check(ok, S::Constructions, "a record out of order or with a bad index or range") &&
           check(next_constituent == t.constituents_.size(), S::Constituents,
                 "a constituent belongs to no construction") &&
           check(constituents, S::Constituents, "a bad name, type, slot, order or cost") &&
           check(nodes, S::Nodes, "construction feature structures overlap or leave their nodes") &&
           check(projections, S::Projections, "a bad constituent index");
  }

  // ---- lexicon --------------------------------------------------------------------------

  bool lexicon() {
    const u64 nc = t.constructions_.size(), ni = t.inflections_.size(), na = t.analyses_.size();
    bool orths = true, forms = true, analyses = true, tokens = true, entries = true, nodes = true;
    for (const format::OrthRecord& o : t.orths_)
      orths &= (o.orth < strings) & (o.construction < nc);
    for (const format::FormRecord& f : t.forms_) {
      forms &= (f.form < strings) & within(f.analyses_begin, f.analyses_count, na);
    }
    for (const format::AnalysisRecord& a : t.analyses_)
      analyses &= (a.lemma < strings) & (a.inflection < ni);
    const u64 nt = t.constraint_text_.size(), nk = t.tokens_.size();
    for (const format::TokenRecord& k : t.tokens_) {
      tokens &= (k.lemma < strings) & (k.parent < nc) &
                within(k.constraints_begin, k.constraints_count, nt);
    }
    for (const format::LexEntryRecord& e : t.lex_entries_) {
      entries &= optional_index(e.lemma, strings) & (e.construction < nc) &
                 optional_index(e.inflection, ni) & optional_index(e.token, nk) &
                 (e.nodes_count != 0) & (e.value_node == kNone || e.value_node < e.nodes_count);
      instance(e.nodes_begin, e.nodes_count, nodes);
    }
    return check(orths, S::Orths, "a bad string or construction index") &&
           check(forms, S::Forms, "a bad string index or analysis range") &&
           check(analyses, S::Analyses, "a bad lemma or inflection index") &&
           check(tokens, S::Tokens, "a bad lemma, parent or constraint range") &&
           check(entries, S::LexEntries, "a bad index or an empty feature structure") &&
           check(nodes, S::Nodes, "lexical-entry feature structures overlap or leave their nodes");
  }

  bool parameters() {
    if (!check(t.parameters_.size() == 1, S::Parameters, "there must be one parameter record")) {
      return false;
    }
    const format::ParametersRecord& p = t.parameters_[0];
    const u64 nc = t.constructions_.size(), ne = t.lex_entries_.size();
    bool ok = optional_index(p.root, nc) & optional_index(p.unknown_word, nc) &
              optional_index(p.general_type_cxn, nc) & optional_index(p.number_singular, ne) &
              optional_index(p.number_plural, ne) & (p.grammar_name < strings) &
              (p.beam_size >= 1) & (p.num_analyses >= 1) & !std::isnan(p.multi_root_penalty);
    return check(ok, S::Parameters, "a bad index or analyzer setting");
  }

  // ---- the n-tuple templates ------------------------------------------------------------

  bool template_set() {
    const u64 groups = t.template_groups_.size();
    if (!check(t.template_sets_.size() <= 1, S::TemplateSets, "more than one template set")) {
      return false;
    }
    if (t.template_sets_.empty()) {
      return check(groups == 0 && t.templates_.empty() && t.template_maps_.empty(), S::TemplateSets,
                   "templates without a template set");
    }
    const format::TemplateSetRecord& r = t.template_sets_[0];
    if (!check(r.version == format::kTemplatesVersion, S::TemplateSets,
               "template records of another version; rebuild the table with ecgc build")) {
      return false;
    }
    return check((r.root_path < strings) & (r.root_group < groups), S::TemplateSets,
                 "a bad root path or group");
  }

  bool template_records() {
    const u64 nv = t.template_values_.size(), nm = t.template_maps_.size();
    bool groups = true, templates = true, facts = true, fields = true, sources = true, skips = true,
         maps = true, entries = true, values = true;
    for (const format::TemplateGroupRecord& g : t.template_groups_)
      groups &=
          (g.name < strings) & within(g.templates_begin, g.templates_count, t.templates_.size());
    for (const format::TemplateRecord& r : t.templates_) {
      templates &= optional_index(r.for_type, types) &
                   within(r.facts_begin, r.facts_count, t.template_facts_.size()) &
                   within(r.fields_begin, r.fields_count, t.template_fields_.size());
    }
    for (const format::TemplateFactRecord& f : t.template_facts_) {
      const bool other = f.op == static_cast<std::uint32_t>(format::FactOp::EqualsText) ||
                         f.op == static_cast<std::uint32_t>(format::FactOp::Same);
      facts &= (f.op < format::kFactOpCount) & (f.path < strings) &
               (other ? f.other < strings : f.other == kNone) & optional_index(f.type, types) &
               optional_index(f.type2, types);
    }
    for (const format::TemplateFieldRecord& f : t.template_fields_) {
      fields &= (f.name < strings) &
                ((f.flags & ~(format::kFieldList | format::kFieldRequired)) == 0) &
                optional_index(f.constant, nv) & optional_index(f.fallback, nv) &
                optional_index(f.map, nm) & optional_index(f.accepts, types) &
                within(f.sources_begin, f.sources_count, t.template_sources_.size()) &
                within(f.skips_begin, f.skips_count, t.template_skips_.size()) &
                ((f.constant == kNone) == (f.sources_count != 0));
    }
    for (const format::TemplateSourceRecord& s : t.template_sources_) {
      const bool group = s.conversion == static_cast<std::uint32_t>(format::Conversion::Group);
      sources &= (s.path < strings) & (s.conversion < format::kConversionCount) &
                 (group ? s.group < t.template_groups_.size() : s.group == kNone);
    }
    for (std::uint32_t s : t.template_skips_)
      skips &= s < types;
    for (const format::TemplateMapRecord& m : t.template_maps_) {
      maps &= (m.name < strings) &
              within(m.entries_begin, m.entries_count, t.template_map_entries_.size()) &
              optional_index(m.fallback, nv);
    }
    for (const format::TemplateMapEntryRecord& e : t.template_map_entries_) {
      entries &=
          optional_index(e.type, types) & (e.type != kNone || e.text < strings) & (e.value < nv);
    }
    // A value's children come after it, so that no value contains itself.
    for (std::uint32_t i = 0; i < nv; ++i) {
      const format::TemplateValueRecord& v = t.template_values_[i];
      const bool container = v.kind == static_cast<std::uint32_t>(format::ValueKind::Array) ||
                             v.kind == static_cast<std::uint32_t>(format::ValueKind::Object);
      values &=
          (v.kind < format::kValueKindCount) & optional_index(v.key, strings) &
          optional_index(v.text, strings) &
          (v.kind != static_cast<std::uint32_t>(format::ValueKind::String) || v.text < strings) &
          (container ? (v.children_begin > i) & within(v.children_begin, v.children_count, nv)
                     : v.children_count == 0);
    }
    return check(groups, S::TemplateGroups, "a bad name or template range") &&
           check(templates, S::Templates, "a bad type or guard or field range") &&
           check(facts, S::TemplateFacts, "a bad operator, path, operand or type") &&
           check(fields, S::TemplateFields, "a bad name, flag, value, map, type or range") &&
           check(sources, S::TemplateSources, "a bad path, conversion or group") &&
           check(skips, S::TemplateSkips, "a bad type") &&
           check(maps, S::TemplateMaps, "a bad name, entry range or default") &&
           check(entries, S::TemplateMapEntries, "a bad type, key or value") &&
           check(values, S::TemplateValues, "a bad kind, string or children range");
  }

  bool run() {
    return header() && sections() && string_refs() && string_lists() && lattices() &&
           type_records() && roles() && schemas() && nodes() && constructions() && lexicon() &&
           parameters() && template_set() && template_records();
  }
};

Result<Table, Error> Table::validate(std::shared_ptr<const Storage> storage,
                                     std::span<const std::byte> bytes) {
  Table t;
  t.storage_ = std::move(storage);
  t.bytes_ = bytes;
  TableValidator v(t, t.bytes_);
  if (!v.run()) return Error{v.error};
  return t;
}

}  // namespace construe
