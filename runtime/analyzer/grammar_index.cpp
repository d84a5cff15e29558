// The per-analyzer digest of the grammar that the chart and the derivations read for every
// sentence (search.hpp).
#include <algorithm>

#include "search.hpp"

namespace construe::analysis {

GrammarIndex::GrammarIndex(const Table& t) {
  const auto constructions = t.constructions();
  omissible_.reserve(constructions.size());
  drop_begin_.reserve(constructions.size() + 1);
  for (const format::ConstructionRecord& c : constructions) {
    std::uint64_t m = 0;
    auto ks = t.constituents(c);
    drop_begin_.push_back(static_cast<std::uint32_t>(drop_roles_.size()));
    for (std::size_t k = 0; k < ks.size(); ++k) {
      if (k < 64 && (ks[k].flags & format::kOmissible)) m |= std::uint64_t{1} << k;
      if (!(ks[k].flags & format::kKeepInRestriction)) drop_roles_.push_back(ks[k].name);
    }
    std::sort(drop_roles_.begin() + drop_begin_.back(), drop_roles_.end());
    omissible_.push_back(m);
  }
  drop_begin_.push_back(static_cast<std::uint32_t>(drop_roles_.size()));
  constituent_drop_.reserve(t.all_constituents().size());
  for (const format::ConstituentRecord& k : t.all_constituents())
    constituent_drop_.push_back((k.flags & format::kKeepInRestriction) ? kNone : k.name);
  const std::uint32_t root = t.parameters().root;
  if (root == kNone || root >= constructions.size()) return;
  root_predict_.assign(t.construction_words(), 0);
  root_predict_[root / 64] |= std::uint64_t{1} << (root % 64);
  for (const format::ConstituentRecord& k : t.constituents(t.construction(root))) {
    auto from = t.predictions(k);
    for (std::size_t w = 0; w < root_predict_.size() && w < from.size(); ++w)
      root_predict_[w] |= from[w];
  }
}

}  // namespace construe::analysis
