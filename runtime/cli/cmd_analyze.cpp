// `ecg analyze`: sentences in, one JSON record per sentence out (docs/analyzer.md).
#include <iostream>

#include "common.hpp"

namespace construe::cli {
namespace po = boost::program_options;

int run_analyze(Args args) {
  TableOptions table_opts;
  AnalyzerOptions a;
  a.semspecs = 1;  // the record and --dot show the best analysis's SemSpec only
  bool dot = false, pretty = false;
  po::options_description opts("options");
  opts.add_options()("help,h", "show this help");
  add_table_options(opts, table_opts);
  opts.add_options()("n", po::value<int>(&a.num_analyses)->default_value(0),
                     "analyses to return (0: the grammar's NUM_ANALYSES_RETURNED)")(
      "dot", po::bool_switch(&dot), "print each SemSpec as Graphviz DOT instead of JSON")(
      "pretty", po::bool_switch(&pretty), "indent the JSON")(
      "max-words", po::value<int>(&a.max_words)->default_value(a.max_words), "refuse longer input")(
      "timeout", po::value<int>(&a.timeout_ms)->default_value(a.timeout_ms),
      "milliseconds per sentence")("strict-meets", po::bool_switch(&a.strict_meets),
                                   "read `meets` as strict adjacency");
  std::vector<std::string> positional;
  if (int rc = parse_args(args, opts, positional, "ecg analyze [options] [SENTENCE ...]"); rc >= 0)
    return rc;
  if (std::string bad = check_options(a); !bad.empty()) {
    std::cerr << "ecg analyze: " << bad << '\n';
    return 2;
  }
  auto table = open_table(table_opts, "analyze");
  if (!table) return 2;
  Analyzer analyzer(*table, a);
  int failures = 0;
  for (const std::string& s : read_sentences(positional, std::cin)) {
    AnalysisResult r = analyzer.analyze(s);
    if (!r.ok) ++failures;
    if (dot) {
      if (!r.analyses.empty()) std::cout << r.analyses.front().semspec.to_dot(s);
      continue;
    }
    std::cout << json_text(analysis_json(*table, s, r), pretty ? 2 : -1) << '\n';
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace construe::cli
