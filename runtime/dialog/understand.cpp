#include "construe/dialog/understand.hpp"

namespace construe::dialog {

nlohmann::json understand(const Table& /*table*/, Analyzer& analyzer,
                          const Specializer& specializer, Discourse& discourse,
                          const std::string& sentence, const ReferenceQuery* world,
                          AnalysisResult* analysis_out) {
  AnalysisResult r = analyzer.analyze(sentence);
  nlohmann::json ntuple;
  if (r.analyses.empty() || !r.ok) {
    std::vector<std::string> missing = unknown_word_messages(r);
    if (!r.error.empty()) missing.push_back(r.error);
    if (missing.empty()) missing.emplace_back("a complete analysis of the sentence");
    ntuple = Specializer::not_understood(sentence, std::move(missing));
  } else {
    ntuple = discourse.resolve(specializer.specialize(r.analyses.front().semspec, sentence), world);
  }
  if (analysis_out) *analysis_out = std::move(r);
  return ntuple;
}

}  // namespace construe::dialog
