// `ecg ntuple`: sentences in, one n-tuple (JSON) per sentence out, with discourse state
// (pronouns, "one", clarification fragments) shared across the sentences of one call.
#include <iostream>

#include "common.hpp"
#include "construe/dialog/understand.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"

namespace construe::cli {
namespace po = boost::program_options;

int run_ntuple(Args args) {
  TableOptions table_opts;
  bool pretty = false;
  po::options_description opts("options");
  opts.add_options()("help,h", "show this help");
  add_table_options(opts, table_opts);
  opts.add_options()("pretty", po::bool_switch(&pretty), "indent the JSON");
  std::vector<std::string> positional;
  if (int rc = parse_args(args, opts, positional, "ecg ntuple [options] [SENTENCE ...]"); rc >= 0)
    return rc;
  auto table = open_table(table_opts, "ntuple");
  if (!table) return 2;
  auto specializer = Specializer::create(*table);
  if (!specializer) {
    std::cerr << "ecg ntuple: " << specializer.error().message << '\n';
    return 2;
  }
  AnalyzerOptions best_meaning_only;
  best_meaning_only.semspecs = 1;  // the n-tuple is made from the best analysis
  Analyzer analyzer(*table, best_meaning_only);
  Discourse discourse(*table, specializer.value().task());
  int failures = 0;
  for (const std::string& s : read_sentences(positional, std::cin)) {
    const nlohmann::json n = dialog::understand(analyzer, specializer.value(), discourse, s).ntuple;
    if (n.value("predicate_type", "") == "not_understood") ++failures;
    std::cout << json_text(n, pretty ? 2 : -1) << '\n';
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace construe::cli
