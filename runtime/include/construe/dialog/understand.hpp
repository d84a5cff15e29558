// One sentence through the language side alone: analysis, specialization and discourse
// resolution, the n-tuple `ecg ntuple` prints and `ecg serve` answers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "construe/analyzer/analyzer.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"
#include "construe/table/table.hpp"

namespace construe::dialog {

// A sentence with no complete analysis gives a not_understood n-tuple naming the unknown
// words. The analysis is handed back through `analysis_out` when given.
nlohmann::json understand(const Table& table, Analyzer& analyzer, const Specializer& specializer,
                          Discourse& discourse, const std::string& sentence,
                          const ReferenceQuery* world, AnalysisResult* analysis_out);

}  // namespace construe::dialog
