// The JSON record of an analysed sentence: the shape `ecg analyze` prints and `ecg serve`
// answers (docs/analyzer.md): tokens, ok/partial, unknown words, the construction tree, the
// SemSpec and the costs.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "construe/analyzer/analyzer.hpp"
#include "construe/table/table.hpp"

namespace construe {

// The construction tree of an analysis from `node` down, as nested JSON.
nlohmann::json tree_json(const Table& t, const AnalysisResult& r, const Analysis& a,
                         std::uint32_t node);
// One JSON record for an analysed sentence.
nlohmann::json analysis_json(const Table& t, std::string_view input, const AnalysisResult& r);

}  // namespace construe
