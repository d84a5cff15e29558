// State shared by the lowering passes (lower.cpp, lower_lexicon.cpp). Private to ecgc.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ecgc/lower.hpp"
#include "lower_fs.hpp"
#include "table_writer.hpp"

namespace ecgc::lower {

namespace fmt = construe::format;

struct Lowering {
  const Grammar& g;
  const Project& project;
  Diagnostics& diags;
  TableWriter w;
  std::array<std::uint32_t, 5> first_type{};
  std::vector<std::optional<Fs>> instances;       // per construction; none: cannot be built
  std::vector<std::uint32_t> instance_nodes;      // per construction: nodes_begin in the table
  std::vector<std::uint32_t> concrete_below;      // per construction: concrete subtypes, itself too
  std::vector<std::uint32_t> constituent_base;    // per construction: its first constituent
  std::uint32_t construction_words = 0;           // u64 words in a bitset over constructions
  std::set<std::string, std::less<>> keep_names;  // constituents reached through from outside
  std::size_t node_count = 0;

  std::uint32_t type_id(Type t) const {
    return first_type[static_cast<std::size_t>(t.lattice)] + t.index;
  }
  std::uint32_t type_id(const std::optional<Type>& t) const {
    return t && t->valid() ? type_id(*t) : fmt::kNone;
  }
  bool usable(std::uint32_t c) const {
    const ConstructionInfo& x = g.constructions[c];
    return !x.general && !x.morph && instances[c].has_value();
  }
  // Writes a feature structure's nodes and arcs; returns the index of its first node.
  std::uint32_t emit_fs(const Fs& fs);
  std::uint32_t emit_constraint_texts(const std::vector<ConstraintInfo>& list,
                                      std::uint32_t& count);
};

void lower_lexicon(Lowering& L);
void lower_templates(Lowering& L);  // lower_templates.cpp

std::string constraint_text(const Grammar& g, const ConstraintInfo& k, bool with_origin);

}  // namespace ecgc::lower
