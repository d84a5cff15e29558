// Snapshot mode (`ecg eval --update`): rewrites the expectations of chosen items from what
// the system does now, in place. A turn's analysis:, unknown:, ntuple:, status: and reply:
// lines are regenerated; fact: and cxn: lines are the grammar engineer's and are kept
// when they hold (a failing one is dropped and reported); a reply~ and world: lines are kept
// when they hold; world: lines are added for what a turn moved. Everything else in the file
// (comments, blank lines, other items, the order of the kept lines) stays as it was.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "construe/corpus/corpus.hpp"
#include "construe/eval/runner.hpp"

namespace construe::eval {

// The key n-tuple expectations of an n-tuple: the scalar leaves that say what was
// understood (predicate, process kind and action, heading, distance, the objects' type,
// colour, size, relation, question kind...), leaving out the utterance and defaults
// (definite, singular, positive degree, the return type of a command or fragment) and a
// protagonist that repeats the addressee.
std::vector<std::string> key_ntuple_lines(const nlohmann::json& ntuple);

// Which kinds of lines --update rewrites: analysis (analysis:, unknown:), semspec (drops a
// failing fact: or cxn:), ntuple, solver (status:, reply:), world. Others are left as they are.
struct UpdateStages {
  bool analysis = true, semspec = true, ntuple = true, solver = true, world = true;
};
// "all" or a comma-separated list of the names above.
std::optional<UpdateStages> parse_update_stages(const std::string& text);

struct UpdateReport {
  int items = 0, files = 0;
  std::vector<std::string> notes;  // dropped lines, items left alone, rewritten files
};

// `runs[i]` is what `items[i]` did. Skipped and :expected-failure items are left alone.
Result<UpdateReport, Error> update_corpus(const std::vector<const corpus::Item*>& items,
                                          const std::vector<const ItemRun*>& runs,
                                          const UpdateStages& stages);

}  // namespace construe::eval
