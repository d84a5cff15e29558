// `ecgc build` and `ecgc dump`.
#include <boost/program_options.hpp>
#include <chrono>
#include <iostream>

#include "commands.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"
#include "ecgc/suppress.hpp"
#include "options.hpp"
#include "verify.hpp"

namespace ecgc::cli {
namespace po = boost::program_options;

int run_build(Args args) {
  std::string prefs, output;
  bool verify = false;
  OutputOptions out;
  po::options_description opts("ecgc build PREFS -o FILE.ecgt [options]");
  opts.add_options()("output,o", po::value<std::string>(&output), "the table file to write")(
      "verify", po::bool_switch(&verify), "reload the table through the runtime and compare");
  add_output_options(opts, out);
  if (int rc = parse_command(args, opts, "prefs", prefs); rc >= 0) return rc;
  if (output.empty()) {
    std::cerr << "ecgc build: missing -o FILE.ecgt\n" << opts;
    return 2;
  }
  auto t0 = std::chrono::steady_clock::now();
  Diagnostics diags;
  std::optional<Project> project = load_project(prefs, diags);
  if (!project) {
    std::cerr << "ecgc: cannot read prefs file '" << prefs << "'\n";
    return 2;
  }
  Grammar grammar = resolve(*project, diags);
  TableSummary summary;
  std::vector<std::byte> bytes;
  if (!diags.has_errors()) bytes = build_table(grammar, *project, diags, summary);
  apply_suppressions(diags, project->sources);
  apply_severity_options(diags, out);
  diags.sort_and_dedupe(project->sources);
  print_text(std::cerr, diags, project->sources);
  if (diags.has_errors()) {
    std::cerr << "ecgc build: " << diags.error_count() << " error(s); no table written\n";
    return 1;
  }
  if (bytes.empty()) {  // no error, yet nothing to write: never leave an empty table behind
    std::cerr << "ecgc build: the table could not be built; no table written\n";
    return 1;
  }
  if (auto error = write_file_atomically(output, bytes)) {
    std::cerr << "ecgc build: " << *error << '\n';
    return 2;
  }
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::cout << output << ": " << summary.constructions << " constructions, " << summary.schemas
            << " schemas, " << summary.types << " types, " << summary.nodes << " nodes, "
            << summary.forms << " word forms, " << summary.lex_entries << " lexical entries, "
            << summary.strings << " strings; " << summary.bytes << " bytes in " << ms << " ms\n";
  if (verify) return verify_table(output, grammar, *project) ? 0 : 1;
  return 0;
}

}  // namespace ecgc::cli
