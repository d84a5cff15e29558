#include "construe/dialog/understand.hpp"

#include <chrono>
#include <utility>

namespace construe::dialog {

namespace {

using Clock = std::chrono::steady_clock;

double micros_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

}  // namespace

Understood understand(Analyzer& analyzer, const Specializer& specializer, Discourse& discourse,
                      std::string_view sentence, const ReferenceQuery* objects) {
  Understood u;
  const auto t0 = Clock::now();
  u.analysis = analyzer.analyze(sentence);
  u.analysis_us = micros_since(t0);
  const auto t1 = Clock::now();
  if (u.analysis.ok && !u.analysis.analyses.empty()) {
    Resolved r = discourse.read(
        specializer.specialize(u.analysis.analyses.front().semspec, sentence), objects);
    u.ntuple = std::move(r.ntuple);
    u.request = std::move(r.request);
  } else {
    // What was missing: the unknown words, the analyzer's error, else a whole analysis.
    std::vector<std::string> missing = unknown_word_messages(u.analysis);
    if (!u.analysis.error.empty() && !u.analysis.uncovered) missing.push_back(u.analysis.error);
    if (missing.empty()) missing.emplace_back("a complete analysis of the utterance");
    u.ntuple = Specializer::not_understood(sentence, std::move(missing));
    u.request = request::from_json(u.ntuple, specializer.task().units);
  }
  u.specialization_us = micros_since(t1);
  return u;
}

}  // namespace construe::dialog
