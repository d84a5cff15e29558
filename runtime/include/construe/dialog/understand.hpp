// The language side of a turn, in one place: a sentence through the analyzer, the
// specializer and the discourse into an n-tuple, and the n-tuple into the typed request
// (construe/request/request.hpp) that the back end reads. `ecg ntuple`, `ecg run`, `ecg chat`
// (through the dialog session) and `ecg eval` all call this, so the same input gives the same
// n-tuple in each of them, understood or not.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "construe/analyzer/analyzer.hpp"
#include "construe/request/request.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace construe::dialog {

struct Understood {
  AnalysisResult analysis;
  nlohmann::json ntuple;  // discourse resolved, or a not_understood n-tuple saying why
  // The n-tuple as a request, or where it breaks the contract (a template that writes
  // what the contract does not allow).
  request::Parsed<request::Request> request{request::Error{"", "not read"}};
  double analysis_us = 0, specialization_us = 0;
};

// The best analysis, specialized and resolved against the discourse (which it updates);
// `objects`, when given, answers which objects a description fits ("the small one").
Understood understand(Analyzer& analyzer, const Specializer& specializer, Discourse& discourse,
                      std::string_view sentence, const ReferenceQuery* objects = nullptr);

}  // namespace construe::dialog
