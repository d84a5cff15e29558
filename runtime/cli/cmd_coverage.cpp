// `ecg coverage [-t TABLE|--lang L] [--examples] [CORPUS...] [--html FILE] [--all]`: which
// constructions, schemas, tokens and word forms the sentences use and which are dead; how
// well each sentence is covered. See docs/eval.md, "ecg coverage".
#include <filesystem>
#include <fstream>
#include <iostream>

#include "common.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/coverage/coverage.hpp"

namespace construe::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kUsage =
    "ecg coverage [-t TABLE|--lang en|es] [--examples] [CORPUS...] [--html FILE] [--all]";

// Every utterance of the corpora, with file:line.
bool corpus_sentences(const std::vector<std::string>& paths, std::vector<coverage::Input>& out) {
  for (const std::string& p : paths) {
    auto c = corpus::read_corpus(p);
    if (!c) {
      std::cerr << "ecg coverage: " << c.error().message << '\n';
      return false;
    }
    for (const corpus::Item& item : c.value().items) {
      for (const corpus::Turn& t : item.turns)
        out.push_back({t.utterance, item.file + ":" + std::to_string(t.line)});
    }
  }
  return true;
}

}  // namespace

int run_coverage(Args args) {
  namespace po = boost::program_options;
  TableOptions table_opts;
  std::string html;
  bool use_examples = false, all = false;
  po::options_description opts("options");
  opts.add_options()("help,h", "print this help");
  add_table_options(opts, table_opts);
  opts.add_options()("examples", po::bool_switch(&use_examples),
                     "measure the table's example sentences (prefs EXAMPLE_SENTENCES)")(
      "html", po::value(&html), "also write a self-contained HTML report to FILE")(
      "all", po::bool_switch(&all), "list every unused token and word form in the text report");
  std::vector<std::string> corpora;
  if (int rc = parse_args(args, opts, corpora, kUsage); rc >= 0) return rc;
  if (corpora.empty() && !use_examples) {
    std::cerr << "ecg coverage: give corpora or --examples\nusage: " << kUsage << '\n';
    return 2;
  }
  auto table = open_table(table_opts, "coverage");
  if (!table) return 2;
  std::vector<coverage::Input> inputs;
  if (use_examples) {
    inputs = coverage::examples(*table);
    if (inputs.empty()) std::cerr << "ecg coverage: the table holds no example sentences\n";
  }
  if (!corpus_sentences(corpora, inputs)) return 2;
  if (inputs.empty()) return 2;
  coverage::Report report = coverage::measure(*table, inputs);
  std::string title;
  for (const std::string& c : corpora)
    title += (title.empty() ? "" : ", ") + c;
  if (use_examples) title += std::string(title.empty() ? "" : " and ") + "the example sentences";
  report.title = title;
  report.table = table_opts.table.empty() ? default_table_path(table_opts.lang, table_opts.task)
                                          : table_opts.table;
  std::cout << coverage::format_text(report, all);
  if (!html.empty()) {
    std::ofstream out(html, std::ios::binary | std::ios::trunc);
    out << coverage::format_html(report);
    if (!out) {
      std::cerr << "ecg coverage: cannot write " << html << '\n';
      return 2;
    }
    std::cout << "\nHTML report: " << html << '\n';
  }
  return 0;
}

}  // namespace construe::cli
