// libFuzzer target for the grammar reader: the input is a small project written as one text,
// its files separated by lines "== KIND" (KIND one of prefs, grm, ont, tokens, ecgmorph, morph,
// mappings; text before the first such line is a .grm file). The files are added to a
// SourceManager in memory, parsed by their readers, resolved and, when nothing is in error,
// lowered to a table that the table loader must accept. No file is read or written, so a run
// is repeatable from its input alone. Seeds: tools/fuzz/corpus/grammar; docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "construe/table/table.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"
#include "ecgc/parse.hpp"

namespace {

struct Part {
  std::string kind;
  std::string text;
};

// Splits the input at its "== KIND" lines.
std::vector<Part> split_parts(std::string_view input) {
  std::vector<Part> parts{{"grm", {}}};
  std::size_t pos = 0;
  while (pos < input.size()) {
    std::size_t end = input.find('\n', pos);
    if (end == std::string_view::npos) end = input.size();
    std::string_view line = input.substr(pos, end - pos);
    if (line.starts_with("== ")) {
      parts.push_back({std::string(line.substr(3)), {}});
    } else {
      parts.back().text.append(line);
      if (end < input.size()) parts.back().text += '\n';
    }
    pos = end + 1;
  }
  return parts;
}

// Adds one part to the project through the reader of its kind; unknown kinds are ignored.
void read_part(const Part& part, std::size_t index, ecgc::Project& project,
               ecgc::Diagnostics& diags) {
  const std::string path = "fuzz/" + std::to_string(index) + "." + part.kind;
  if (part.kind == "prefs") {
    if (project.prefs) return;  // one prefs file per project
    const ecgc::FileId id = project.sources.add(path, part.text);
    project.prefs = ecgc::parse_prefs(id, project.sources, diags);
  } else if (part.kind == "grm") {
    const ecgc::FileId id = project.sources.add(path, part.text);
    if (project.groups.empty()) project.groups.push_back({"fuzz", {}, {}});
    std::string package = "global";
    project.groups.back().files.push_back(ecgc::parse_grammar(id, project.sources, diags, package));
  } else if (part.kind == "ont") {
    const ecgc::FileId id = project.sources.add(path, part.text);
    project.ontologies.push_back(ecgc::parse_ontology(id, project.sources, diags));
  } else if (part.kind == "tokens") {
    const ecgc::FileId id = project.sources.add(path, part.text);
    project.tokens.push_back(ecgc::parse_tokens(id, project.sources, diags));
  } else if (part.kind == "ecgmorph") {
    const ecgc::FileId id = project.sources.add(path, part.text);
    project.morphologies.push_back(ecgc::parse_morph_dictionary(id, project.sources, diags));
  } else if (part.kind == "morph") {
    const ecgc::FileId id = project.sources.add(path, part.text);
    project.inflections = ecgc::parse_inflection_table(id, project.sources, diags);
  } else if (part.kind == "mappings") {
    const ecgc::FileId id = project.sources.add(path, part.text);
    project.mappings = ecgc::parse_mappings(id, project.sources, diags);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  ecgc::Project project;
  project.base_dir = "fuzz";
  ecgc::Diagnostics diags;
  const std::vector<Part> parts = split_parts(input);
  for (std::size_t i = 0; i < parts.size(); ++i)
    read_part(parts[i], i, project, diags);
  const ecgc::Grammar grammar = ecgc::resolve(project, diags);
  if (diags.has_errors()) return 0;
  ecgc::TableSummary summary;
  std::vector<std::byte> bytes = ecgc::build_table(grammar, project, diags, summary);
  if (diags.has_errors()) return 0;
  // What the compiler writes without an error, the runtime must load.
  auto table = construe::Table::from_bytes(std::move(bytes));
  if (!table) {
    std::fprintf(stderr, "fuzz_grammar: the written table is refused: %s\n",
                 table.error().message.c_str());
    std::abort();
  }
  return 0;
}
