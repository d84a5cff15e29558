#include "workspace.hpp"

#include <chrono>
#include <filesystem>

#include "ecgc/incremental.hpp"
#include "ecgc/parse.hpp"
#include "ecgc/suppress.hpp"
#include "text.hpp"

namespace ecgc::lsp {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::unique_ptr<LoadedProject> finish_loading(std::optional<Project> project, Diagnostics diags,
                                              std::string prefs_path, double parse_ms) {
  if (!project) return nullptr;
  auto p = std::make_unique<LoadedProject>();
  p->prefs_path = std::move(prefs_path);
  p->project = std::move(*project);
  p->load_diags = std::move(diags);
  for (std::uint32_t i = 0; i < p->project.sources.size(); ++i) {
    p->files.emplace(normal_path(p->project.sources.path(FileId{i})), FileId{i});
  }
  refresh(*p);
  p->last.parse_ms = parse_ms;
  return p;
}

}  // namespace

FileId LoadedProject::file(const std::string& normal) const {
  auto it = files.find(normal);
  return it == files.end() ? FileId{} : it->second;
}

std::unique_ptr<LoadedProject> load_prefs_project(const std::string& prefs_path) {
  auto t0 = Clock::now();
  Diagnostics diags;
  std::string path = normal_path(prefs_path);
  std::optional<Project> project = load_project(path, diags);
  return finish_loading(std::move(project), std::move(diags), path, ms_since(t0));
}

std::unique_ptr<LoadedProject> load_file_project(const std::string& path) {
  auto t0 = Clock::now();
  Diagnostics diags;
  std::optional<Project> project = load_single_file(normal_path(path), diags);
  return finish_loading(std::move(project), std::move(diags), "", ms_since(t0));
}

std::unique_ptr<LoadedProject> load_text_project(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  auto t0 = Clock::now();
  Diagnostics diags;
  std::string normal = normal_path(path);
  Project project;
  project.base_dir = fs::path(normal).parent_path().string();
  FileId id = project.sources.add(normal, text);
  ImportGroup group;
  group.path = normal;
  std::string package = "global";
  group.files.push_back(parse_grammar(id, project.sources, diags, package));
  project.groups.push_back(std::move(group));
  return finish_loading(std::move(project), std::move(diags), "", ms_since(t0));
}

void refresh(LoadedProject& p) {
  auto t0 = Clock::now();
  p.diags = p.load_diags;
  p.grammar = resolve(p.project, p.diags);
  apply_suppressions(p.diags, p.project.sources);
  p.diags.sort_and_dedupe(p.project.sources);
  p.last.resolve_ms = ms_since(t0);
  auto t1 = Clock::now();
  p.symbols = index_symbols(p.project, p.grammar);
  p.last.index_ms = ms_since(t1);
}

bool update_file(std::unique_ptr<LoadedProject>& p, const std::string& normal, std::string text,
                 const std::map<std::string, std::string>& texts) {
  FileId id = p->file(normal);
  if (!id.valid()) return false;
  auto t0 = Clock::now();
  Reparse r = reparse_file(p->project, id, std::move(text), p->load_diags);
  if (r == Reparse::NotInProject) return false;
  if (r == Reparse::NeedsReload) {
    std::unique_ptr<LoadedProject> fresh =
        p->prefs_path.empty() ? nullptr : load_prefs_project(p->prefs_path);
    if (!fresh) return true;  // unreadable now: keep what was loaded
    for (const auto& [path, unsaved] : texts) {
      FileId f = fresh->file(path);
      if (f.valid() && file_role(fresh->project, f) != FileRole::Prefs) {
        reparse_file(fresh->project, f, unsaved, fresh->load_diags);
      }
    }
    refresh(*fresh);
    p = std::move(fresh);
    return true;
  }
  double parse_ms = ms_since(t0);
  refresh(*p);
  p->last.parse_ms = parse_ms;
  return true;
}

}  // namespace ecgc::lsp
