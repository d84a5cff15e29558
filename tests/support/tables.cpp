#include "support/tables.hpp"

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"

namespace construe::testing {

std::optional<Table> compile_table(const std::string& prefs, std::string* diagnostics) {
  ecgc::Diagnostics diags;
  auto project = ecgc::load_project(prefs, diags);
  if (!project) return std::nullopt;
  ecgc::Grammar grammar = ecgc::resolve(*project, diags);
  ecgc::TableSummary summary;
  std::vector<std::byte> bytes;
  if (!diags.has_errors()) bytes = ecgc::build_table(grammar, *project, diags, summary);
  if (diags.has_errors()) {
    if (diagnostics) {
      std::ostringstream out;
      diags.sort_and_dedupe(project->sources);
      ecgc::print_text(out, diags, project->sources);
      *diagnostics = out.str();
    }
    return std::nullopt;
  }
  auto table = Table::from_bytes(std::move(bytes));
  if (!table) {
    if (diagnostics) *diagnostics = table.error().message;
    return std::nullopt;
  }
  return std::move(table).value();
}

std::string icsi_dir() {
  std::string dir = std::string(CONSTRUE_SHARED_DIR) + "/ecg-grammars";
  return std::filesystem::exists(dir + "/compRobots.prefs") ? dir : "";
}

std::string comp_robots_prefs_with(const std::string& extra_lines) {
  namespace fs = std::filesystem;
  static int counter = 0;
  fs::path dir = fs::temp_directory_path() /
                 ("construe-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::create_directories(dir);
  fs::path prefs = dir / "test.prefs";
  std::ofstream out(prefs);
  out << "BASE = " << icsi_dir() << "\ninclude " << icsi_dir() << "/compRobots.prefs\n"
      << extra_lines << '\n';
  return prefs.string();
}

}  // namespace construe::testing
