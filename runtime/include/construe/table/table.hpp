// The construction table at run time: a read-only mapping of an .ecgt file, validated once
// when opened (every offset, count and index), then read in place through cheap views.
// Nothing is copied or parsed at load. The format is construe/table_format.hpp.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "construe/result.hpp"
#include "construe/table_format.hpp"

namespace construe {

using StringId = std::uint32_t;
using TypeId = std::uint32_t;
using ConstructionIndex = std::uint32_t;

class Table {
 public:
  // Maps `path` read-only and validates it.
  static Result<Table, Error> open(const std::string& path);
  // Validates a table held in memory (taken over by the Table).
  static Result<Table, Error> from_bytes(std::vector<std::byte> bytes);

  // ---- strings and types --------------------------------------------------------------
  std::string_view str(StringId id) const;
  std::size_t string_count() const { return string_refs_.size(); }
  std::span<const format::TypeRecord> types() const { return types_; }
  const format::LatticeRecord& lattice(format::Lattice l) const {
    return lattices_[static_cast<std::size_t>(l)];
  }
  format::Lattice lattice_of(TypeId t) const {
    return static_cast<format::Lattice>(types_[t].lattice);
  }
  std::string_view type_name(TypeId t) const { return str(types_[t].name); }
  std::span<const std::uint32_t> parents(TypeId t) const {
    return type_parents_.subspan(types_[t].parents_begin, types_[t].parents_count);
  }
  // Constant time: `sub` is `super` or below it (same lattice).
  bool subtype(TypeId sub, TypeId super) const;
  bool comparable(TypeId a, TypeId b) const { return subtype(a, b) || subtype(b, a); }
  // Linear search by name within one lattice; for tools, not for the analyzer's hot path.
  std::optional<TypeId> find_type(format::Lattice l, std::string_view name) const;

  // ---- schemas and constructions ------------------------------------------------------
  std::span<const format::SchemaRecord> schemas() const { return schemas_; }
  std::span<const format::RoleRecord> roles(const format::SchemaRecord& s) const {
    return roles_.subspan(s.roles_begin, s.roles_count);
  }
  std::span<const format::ConstructionRecord> constructions() const { return constructions_; }
  const format::ConstructionRecord& construction(ConstructionIndex c) const {
    return constructions_[c];
  }
  ConstructionIndex construction_of(TypeId t) const {
    return t - lattice(format::Lattice::Construction).first_type;
  }
  std::string_view construction_name(ConstructionIndex c) const {
    return type_name(constructions_[c].type);
  }
  std::span<const format::ConstituentRecord> constituents(
      const format::ConstructionRecord& c) const {
    return constituents_.subspan(c.constituents_begin, c.constituents_count);
  }
  std::span<const format::ConstituentRecord> all_constituents() const { return constituents_; }
  std::span<const format::RoleRecord> evokes(const format::ConstructionRecord& c) const {
    return roles_.subspan(c.evokes_begin, c.evokes_count);
  }
  std::span<const std::uint32_t> constraint_texts(std::uint32_t begin, std::uint32_t count) const {
    return constraint_text_.subspan(begin, count);
  }
  // The canonical feature structure of a construction (empty when it cannot be built).
  std::span<const format::NodeRecord> nodes(std::uint32_t begin, std::uint32_t count) const {
    return nodes_.subspan(begin, count);
  }
  std::span<const format::ArcRecord> arcs(const format::NodeRecord& n) const {
    return arcs_.subspan(n.arcs_begin, n.arcs_count);
  }
  std::span<const std::uint64_t> fillers(const format::ConstituentRecord& k) const {
    return fillers_.subspan(k.fillers_begin, construction_words());
  }
  std::span<const std::uint64_t> predictions(const format::ConstituentRecord& k) const {
    return predictions_.subspan(k.predictions_begin, construction_words());
  }
  std::span<const std::uint32_t> projections(const format::ConstructionRecord& c) const {
    return projections_.subspan(c.projections_begin, c.projections_count);
  }
  std::size_t construction_words() const { return (constructions_.size() + 63) / 64; }

  // ---- lexicon ------------------------------------------------------------------------
  // Lexical constructions whose orth is exactly `word`.
  std::span<const format::OrthRecord> orths(std::string_view word) const;
  std::span<const format::OrthRecord> all_orths() const { return orths_; }
  // The dictionary entry of a word form, if any.
  const format::FormRecord* form(std::string_view word) const;
  std::span<const format::FormRecord> forms() const { return forms_; }
  std::span<const format::AnalysisRecord> analyses(const format::FormRecord& f) const {
    return analyses_.subspan(f.analyses_begin, f.analyses_count);
  }
  std::span<const format::AnalysisRecord> all_analyses() const { return analyses_; }
  std::span<const format::InflectionRecord> inflections() const { return inflections_; }
  // Lexical entries for (lemma, inflection).
  std::span<const format::LexEntryRecord> entries(std::string_view lemma,
                                                  std::uint32_t inflection) const;
  std::span<const format::LexEntryRecord> all_entries() const { return lex_entries_; }
  std::span<const format::TokenRecord> tokens() const { return tokens_; }

  // ---- everything else ----------------------------------------------------------------
  const format::ParametersRecord& parameters() const { return parameters_[0]; }
  std::span<const format::MappingRecord> mappings() const { return mappings_; }
  std::span<const std::uint32_t> examples() const { return examples_; }
  // The n-tuple templates (docs/templates.md), validated: every index and TypeId in range.
  // No template set: the grammar has no templates.
  const format::TemplateSetRecord* template_set() const {
    return template_sets_.empty() ? nullptr : template_sets_.data();
  }
  std::span<const format::TemplateGroupRecord> template_groups() const { return template_groups_; }
  std::span<const format::TemplateRecord> templates() const { return templates_; }
  std::span<const format::TemplateFactRecord> template_facts() const { return template_facts_; }
  std::span<const format::TemplateFieldRecord> template_fields() const { return template_fields_; }
  std::span<const format::TemplateSourceRecord> template_sources() const {
    return template_sources_;
  }
  std::span<const std::uint32_t> template_skips() const { return template_skips_; }
  std::span<const format::TemplateMapRecord> template_maps() const { return template_maps_; }
  std::span<const format::TemplateMapEntryRecord> template_map_entries() const {
    return template_map_entries_;
  }
  std::span<const format::TemplateValueRecord> template_values() const { return template_values_; }
  std::span<const format::ReplyRecord> replies() const { return replies_; }
  std::uint64_t checksum() const { return header().checksum; }
  std::uint64_t source_hash() const { return header().source_hash; }
  std::size_t size_bytes() const { return bytes_.size(); }

 private:
  struct Storage;  // the mapping or the owned bytes
  Table() = default;
  static Result<Table, Error> validate(std::shared_ptr<const Storage> storage,
                                       std::span<const std::byte> bytes);
  const format::Header& header() const;
  friend struct TableValidator;

  std::shared_ptr<const Storage> storage_;
  std::span<const std::byte> bytes_;
  std::span<const format::StringRef> string_refs_;
  std::span<const char> string_bytes_;
  std::span<const format::LatticeRecord> lattices_;
  std::span<const format::TypeRecord> types_;
  std::span<const std::uint32_t> type_parents_;
  std::span<const std::uint64_t> ancestors_;
  std::span<const format::SchemaRecord> schemas_;
  std::span<const format::RoleRecord> roles_;
  std::span<const format::ConstructionRecord> constructions_;
  std::span<const format::ConstituentRecord> constituents_;
  std::span<const format::NodeRecord> nodes_;
  std::span<const format::ArcRecord> arcs_;
  std::span<const std::uint64_t> fillers_;
  std::span<const std::uint32_t> projections_;
  std::span<const std::uint64_t> predictions_;
  std::span<const format::OrthRecord> orths_;
  std::span<const format::FormRecord> forms_;
  std::span<const format::AnalysisRecord> analyses_;
  std::span<const format::InflectionRecord> inflections_;
  std::span<const format::LexEntryRecord> lex_entries_;
  std::span<const format::TokenRecord> tokens_;
  std::span<const std::uint32_t> constraint_text_;
  std::span<const format::ParametersRecord> parameters_;
  std::span<const format::MappingRecord> mappings_;
  std::span<const std::uint32_t> examples_;
  std::span<const format::ReplyRecord> replies_;
  std::span<const format::TemplateSetRecord> template_sets_;
  std::span<const format::TemplateGroupRecord> template_groups_;
  std::span<const format::TemplateRecord> templates_;
  std::span<const format::TemplateFactRecord> template_facts_;
  std::span<const format::TemplateFieldRecord> template_fields_;
  std::span<const format::TemplateSourceRecord> template_sources_;
  std::span<const std::uint32_t> template_skips_;
  std::span<const format::TemplateMapRecord> template_maps_;
  std::span<const format::TemplateMapEntryRecord> template_map_entries_;
  std::span<const format::TemplateValueRecord> template_values_;
};

// The checksum a table's header must hold: XXH3-64 of every byte after the header.
std::uint64_t table_checksum(std::span<const std::byte> bytes);

// The name of a section, for messages ("lexicon entries", "strings", ...).
std::string_view section_name(format::SectionId id);

}  // namespace construe
