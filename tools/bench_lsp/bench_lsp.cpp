// Measures what `ecgc lsp` does after each change of a document: the changed file parsed
// again, the project resolved and checked, the symbol index rebuilt. Prints the median and
// the worst of each phase over N edits that alternately add and remove a defect (an
// undefined parent) at the end of one grammar file, in wall-clock and processor time (on a
// busy machine the wall-clock figures mostly measure waiting).
//
//   bench_lsp [--prefs FILE] [--file GRAMMAR_FILE] [--edits N]
//
// Without --file the project's largest grammar file is edited.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "construe/bench/stats.hpp"
#include "text.hpp"
#include "workspace.hpp"

namespace {

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1000.0 + static_cast<double>(ts.tv_nsec) / 1e6;
}

double worst(const std::vector<double>& v) {
  return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

std::string largest_grammar_file(const ecgc::Project& p) {
  std::string best;
  std::size_t size = 0;
  for (const ecgc::ImportGroup& g : p.groups) {
    for (const ecgc::ast::GrammarFile& f : g.files) {
      if (p.sources.text(f.file).size() > size) {
        size = p.sources.text(f.file).size();
        best = std::string(p.sources.path(f.file));
      }
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string prefs = std::string(CONSTRUE_SHARED_DIR) + "/ecg-grammars/compRobots.prefs";
  std::string file;
  int edits = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--prefs") == 0)
      prefs = argv[i + 1];
    else if (std::strcmp(argv[i], "--file") == 0)
      file = argv[i + 1];
    else if (std::strcmp(argv[i], "--edits") == 0)
      edits = std::max(1, std::atoi(argv[i + 1]));
  }
  double cpu0 = cpu_ms();
  auto project = ecgc::lsp::load_prefs_project(prefs);
  if (!project) {
    std::fprintf(stderr, "bench_lsp: cannot read %s\n", prefs.c_str());
    return 2;
  }
  std::printf("loaded %s: %.1f ms wall, %.1f ms processor\n", prefs.c_str(), project->last.total(),
              cpu_ms() - cpu0);
  if (file.empty()) file = largest_grammar_file(project->project);
  std::string path = ecgc::lsp::normal_path(file);
  ecgc::FileId id = project->file(path);
  if (!id.valid()) {
    std::fprintf(stderr, "bench_lsp: %s is not part of the project\n", path.c_str());
    return 2;
  }
  std::string original(project->project.sources.text(id));
  std::vector<double> parse, resolve, index, total, cpu;
  for (int i = 0; i < edits; ++i) {
    std::string text = original;
    if (i % 2 == 0) text += "\nschema BenchEdit" + std::to_string(i) + "\n  subcase of Missing\n";
    double c0 = cpu_ms();
    ecgc::lsp::update_file(project, path, std::move(text), {});
    cpu.push_back(cpu_ms() - c0);
    const ecgc::lsp::Timing& t = project->last;
    parse.push_back(t.parse_ms);
    resolve.push_back(t.resolve_ms);
    index.push_back(t.index_ms);
    total.push_back(t.total());
  }
  std::printf("edited %s (%zu bytes) %d times, %zu diagnostics at the end\n", path.c_str(),
              original.size(), edits, project->diags.items().size());
  std::printf("  phase      median ms   worst ms   (wall clock)\n");
  std::printf("  parse      %9.2f  %9.2f\n", construe::bench::median(parse), worst(parse));
  std::printf("  resolve    %9.2f  %9.2f\n", construe::bench::median(resolve), worst(resolve));
  std::printf("  index      %9.2f  %9.2f\n", construe::bench::median(index), worst(index));
  std::printf("  total      %9.2f  %9.2f\n", construe::bench::median(total), worst(total));
  std::printf("  processor  %9.2f  %9.2f   (the whole update, processor time)\n",
              construe::bench::median(cpu), worst(cpu));
  return 0;
}
