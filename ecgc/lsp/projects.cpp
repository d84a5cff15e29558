// Finding the project of a file: the prefs file the client named, a project already loaded,
// the nearest prefs file including the file, or else the file on its own.
#include <algorithm>
#include <filesystem>

#include "session.hpp"

namespace ecgc::lsp {
namespace {

namespace fs = std::filesystem;

// How far up from a file's folder a prefs file is looked for, and how many are tried.
constexpr int kMaxFolderLevels = 16;
constexpr std::size_t kMaxPrefsTried = 16;
constexpr std::size_t kMaxFolderEntries = 4000;

bool is_grammar_path(const std::string& path) {
  for (const char* ext : {".grm", ".ecg", ".cxn", ".sch"}) {
    if (path.ends_with(ext)) return true;
  }
  return false;
}

std::optional<std::size_t> add_project(Session& s, std::unique_ptr<LoadedProject> p) {
  if (!p) return std::nullopt;
  // Files open in the editor count with their unsaved text.
  for (const auto& [path, doc] : s.documents) {
    if (p->file(path).valid()) update_file(p, path, doc.text, open_texts(s));
  }
  s.projects.push_back(std::move(p));
  return s.projects.size() - 1;
}

std::vector<std::string> prefs_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".prefs") out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The prefs files one and two folder levels below `dir`, in name order, skipping hidden
// folders: a token file beside the grammars' folders (tokens/ next to grammars/en-robot/)
// belongs to a project whose prefs is not in a folder above it. At most `budget` folder
// entries are read.
std::vector<std::string> prefs_below(const fs::path& dir, int depth, std::size_t& budget) {
  std::vector<fs::path> subfolders;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end && budget > 0; it.increment(ec)) {
    --budget;
    std::string name = it->path().filename().string();
    std::error_code entry_ec;
    if (!name.starts_with('.') && name != "node_modules" && it->is_directory(entry_ec)) {
      subfolders.push_back(it->path());
    }
  }
  std::sort(subfolders.begin(), subfolders.end());
  std::vector<std::string> out;
  for (const fs::path& sub : subfolders) {
    for (std::string& p : prefs_in(sub))
      out.push_back(std::move(p));
    if (depth > 1) {
      for (std::string& p : prefs_below(sub, depth - 1, budget))
        out.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> open_texts(const Session& s) {
  std::map<std::string, std::string> texts;
  for (const auto& [path, doc] : s.documents)
    texts.emplace(path, doc.text);
  return texts;
}

std::optional<std::size_t> try_prefs(Session& s, const std::string& prefs) {
  std::string normal = normal_path(prefs);
  for (std::size_t i = 0; i < s.projects.size(); ++i) {
    if (s.projects[i]->prefs_path == normal) return i;
  }
  if (!s.tried_prefs.insert(normal).second) return std::nullopt;
  std::unique_ptr<LoadedProject> p = load_prefs_project(normal);
  if (!p) {
    log_message(s, 2, "cannot read the prefs file " + normal);
    return std::nullopt;
  }
  log_message(s, 3, "loaded " + normal + " in " + std::to_string(p->last.total()) + " ms");
  return add_project(s, std::move(p));
}

std::optional<std::size_t> project_for(Session& s, const std::string& normal) {
  if (s.configured_prefs) {
    if (auto i = try_prefs(s, *s.configured_prefs); i && s.projects[*i]->file(normal).valid()) {
      return i;
    }
  }
  for (std::size_t i = 0; i < s.projects.size(); ++i) {
    if (s.projects[i]->file(normal).valid()) return i;
  }
  // The folders above the file, nearest first; then the folders beside them.
  std::vector<fs::path> above;
  for (fs::path dir = fs::path(normal).parent_path();
       !dir.empty() && above.size() < static_cast<std::size_t>(kMaxFolderLevels);
       dir = dir.parent_path()) {
    above.push_back(dir);
    if (dir == dir.root_path()) break;
  }
  std::size_t tried = 0;
  auto try_all = [&](const std::vector<std::string>& candidates) -> std::optional<std::size_t> {
    for (const std::string& prefs : candidates) {
      if (tried++ >= kMaxPrefsTried) return std::nullopt;
      if (auto i = try_prefs(s, prefs); i && s.projects[*i]->file(normal).valid()) return i;
    }
    return std::nullopt;
  };
  for (const fs::path& dir : above) {
    if (auto i = try_all(prefs_in(dir))) return i;
  }
  std::size_t budget = kMaxFolderEntries;
  for (const fs::path& dir : above) {
    if (dir == dir.root_path()) break;
    if (auto i = try_all(prefs_below(dir, 2, budget))) return i;
  }
  if (!is_grammar_path(normal)) {
    log_message(s, 2, "no prefs file includes " + normal + "; it is not checked");
    return std::nullopt;
  }
  log_message(s, 2, "no prefs file includes " + normal + "; it is checked on its own");
  auto it = s.documents.find(normal);
  std::unique_ptr<LoadedProject> p = load_file_project(normal);
  // Not on disk (a new, unsaved file): checked from the editor's text alone.
  if (!p && it != s.documents.end()) p = load_text_project(normal, it->second.text);
  return add_project(s, std::move(p));
}

}  // namespace ecgc::lsp
