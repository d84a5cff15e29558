// lint, check-file, stats and checks: the front end without code generation.
#include <boost/program_options.hpp>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "ecgc/checks.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/suppress.hpp"
#include "options.hpp"

namespace ecgc::cli {
namespace po = boost::program_options;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int finish(Diagnostics& diags, const SourceManager& sources, const OutputOptions& out) {
  apply_suppressions(diags, sources);
  apply_severity_options(diags, out);
  diags.sort_and_dedupe(sources);
  if (out.json) {
    print_json(std::cout, diags, sources);
  } else {
    // Composed first and written at once: std::cerr is unbuffered, and a garbage file's
    // thousands of diagnostics took seconds as separate writes.
    std::ostringstream text;
    print_text(text, diags, sources);
    if (!diags.items().empty() || out.summary) {
      text << diags.error_count() << " error(s), " << diags.warning_count() << " warning(s)\n";
    }
    std::cerr << text.str() << std::flush;
  }
  return diags.has_errors() ? 1 : 0;
}

// Every file the grammar pulled in, in the order read; those outside the prefs file's folder
// (reached through ../, an absolute path or a link) are marked, so that a user can see what
// a grammar reads besides its own files.
void print_files_read(std::ostream& os, const std::string& prefs, const SourceManager& sources) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path home = fs::weakly_canonical(fs::absolute(prefs).parent_path(), ec);
  std::ostringstream text;
  std::size_t outside = 0;
  for (std::uint32_t i = 0; i < sources.size(); ++i) {
    const std::string path(sources.path(FileId{i}));
    const fs::path real = fs::weakly_canonical(fs::absolute(path), ec);
    const std::string rel = real.lexically_relative(home).string();
    const bool out_of_folder = rel.empty() || rel == ".." || rel.starts_with("../");
    outside += out_of_folder ? 1 : 0;
    text << "  " << path;
    if (out_of_folder) text << "  (outside " << home.string() << ": " << real.string() << ")";
    text << '\n';
  }
  os << sources.size() << " file(s) read, " << outside << " outside the grammar's folder:\n"
     << text.str() << std::flush;
}

}  // namespace

int run_lint(Args args) {
  std::string prefs;
  OutputOptions out;
  po::options_description opts("ecgc lint PREFS [options]");
  add_output_options(opts, out);
  if (int rc = parse_command(args, opts, "prefs", prefs); rc >= 0) return rc;
  Diagnostics diags;
  std::optional<Project> project = load_project(prefs, diags);
  if (!project) {
    std::cerr << "ecgc: cannot read prefs file '" << prefs << "'\n";
    return 2;
  }
  Grammar grammar = resolve(*project, diags);
  const int rc = finish(diags, project->sources, out);
  if (out.summary && !out.json) print_files_read(std::cerr, prefs, project->sources);
  return rc;
}

int run_check_file(Args args) {
  std::string file;
  OutputOptions out;
  po::options_description opts(
      "ecgc check-file FILE.grm [options]\n\nChecks one grammar file on its own: every name it "
      "uses must be defined in it\n(use `ecgc lint PREFS` to check a file within its grammar)");
  add_output_options(opts, out);
  if (int rc = parse_command(args, opts, "file", file); rc >= 0) return rc;
  Diagnostics diags;
  std::optional<Project> project = load_single_file(file, diags);
  if (!project) {
    std::cerr << "ecgc: cannot read grammar file '" << file << "'\n";
    return 2;
  }
  Grammar grammar = resolve(*project, diags);
  return finish(diags, project->sources, out);
}

int run_stats(Args args) {
  std::string prefs;
  OutputOptions out;
  po::options_description opts("ecgc stats PREFS [options]");
  add_output_options(opts, out);
  if (int rc = parse_command(args, opts, "prefs", prefs); rc >= 0) return rc;
  Diagnostics diags;
  std::clock_t cpu0 = std::clock();
  auto t0 = Clock::now();
  std::optional<Project> project = load_project(prefs, diags);
  double load_ms = ms_since(t0);
  if (!project) {
    std::cerr << "ecgc: cannot read prefs file '" << prefs << "'\n";
    return 2;
  }
  auto t1 = Clock::now();
  Grammar g = resolve(*project, diags);
  double resolve_ms = ms_since(t1);
  // Processor time too: on a busy machine the wall-clock figures mostly measure waiting.
  double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::size_t general = 0, concrete = 0;
  for (const auto& c : g.constructions)
    (c.general ? general : concrete)++;
  std::size_t forms = 0, analyses = 0;
  for (const auto& d : project->morphologies) {
    forms += d.forms.size();
    for (const auto& f : d.forms)
      analyses += f.analyses.size();
  }
  std::size_t token_entries = 0;
  for (const auto& t : project->tokens)
    token_entries += t.entries.size();
  std::size_t files = 0;
  for (const auto& grp : project->groups)
    files += grp.files.size();
  std::size_t builtin = 0;
  for (const auto& o : g.ontology)
    builtin += o.builtin ? 1 : 0;
  std::cout << "packages              " << g.packages.size() << " selected\n"
            << "grammar files         " << files << " in " << project->groups.size()
            << " import paths\n"
            << "schemas               " << g.schemas.size() << '\n'
            << "constructions         " << g.constructions.size() << " (" << concrete
            << " concrete, " << general << " general)\n"
            << "ontology types        " << g.ontology.size() - builtin << " (+" << builtin
            << " built-in)\n"
            << "tokens                " << g.tokens.size() << " (of " << token_entries
            << " entries)\n"
            << "morphology forms      " << forms << " read (" << analyses << " analyses), "
            << g.word_forms.size() << " relevant to the grammar\n"
            << "inflections           " << g.inflections.size() << '\n'
            << "time: load+parse " << load_ms << " ms, resolve+check " << resolve_ms
            << " ms, total " << load_ms + resolve_ms << " ms (processor " << cpu_ms << " ms)\n"
            << "diagnostics           " << diags.error_count() << " error(s), "
            << diags.warning_count() << " warning(s) (ecgc lint shows them)\n";
  return diags.has_errors() ? 1 : 0;
}

int run_checks(Args) {
  for (const CheckInfo& c : check_catalogue()) {
    std::cout << c.id << "  " << (c.severity == Severity::Error ? "error  " : "warning") << "  "
              << c.summary << (c.icsi_tolerates ? " [ICSI tolerates; an error with --strict]" : "")
              << '\n';
  }
  return 0;
}

}  // namespace ecgc::cli
