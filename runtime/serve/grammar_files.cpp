#include "grammar_files.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace construe::serve {

namespace fs = std::filesystem;

namespace {

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\"");
  return std::string(s.substr(b, e - b + 1));
}

struct Prefs {
  std::map<std::string, std::vector<std::string>> lists;
  std::map<std::string, std::string> scalars;
};

// `KEY ::== items ;` blocks and `KEY = value` lines; `//` comments are dropped.
Prefs read_prefs(const fs::path& prefs) {
  Prefs p;
  std::ifstream in(prefs);
  std::string line, block;
  while (std::getline(in, line)) {
    if (auto c = line.find("//"); c != std::string::npos) line.erase(c);
    if (auto open = line.find("::=="); open != std::string::npos) {
      block = trimmed(line.substr(0, open));
      p.lists[block];
      continue;
    }
    if (!block.empty()) {
      if (trimmed(line) == ";") {
        block.clear();
      } else if (!trimmed(line).empty()) {
        p.lists[block].push_back(trimmed(line));
      }
      continue;
    }
    if (auto eq = line.find('='); eq != std::string::npos)
      p.scalars[trimmed(line.substr(0, eq))] = trimmed(line.substr(eq + 1));
  }
  return p;
}

fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

void add_folder(const fs::path& dir, const std::set<std::string>& extensions,
                std::set<fs::path>& out) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string ext = it->path().extension().string();
    if (!ext.empty() && extensions.count(ext.substr(1))) out.insert(normal(it->path()));
  }
}

}  // namespace

std::vector<fs::path> grammar_files(const fs::path& prefs) {
  const fs::path base = normal(prefs).parent_path();
  const Prefs p = read_prefs(prefs);
  std::set<std::string> extensions{"grm"};
  if (auto e = p.scalars.find("GRAMMAR_EXTENSIONS"); e != p.scalars.end()) {
    extensions.clear();
    std::istringstream words(e->second);
    for (std::string w; words >> w;)
      extensions.insert(w);
  }
  std::set<fs::path> found;
  std::error_code ec;
  for (const char* key : {"IMPORT_PATHS", "GRAMMAR_PATHS"}) {
    auto it = p.lists.find(key);
    if (it == p.lists.end()) continue;
    for (const std::string& item : it->second)
      add_folder(base / item, extensions, found);
  }
  for (const char* key : {"ONTOLOGY_PATHS", "TOKEN_PATH", "MORPHOLOGY_PATH"}) {
    auto it = p.lists.find(key);
    if (it == p.lists.end()) continue;
    for (const std::string& item : it->second) {
      if (fs::is_directory(base / item, ec)) {
        add_folder(base / item, {"ont", "tokens", "ecgmorph", "morph"}, found);
      } else if (fs::is_regular_file(base / item, ec)) {
        found.insert(normal(base / item));
      }
    }
  }
  for (const char* key : {"TABLE_PATH", "TEMPLATE_PATH", "MAPPING_PATH"}) {
    auto it = p.scalars.find(key);
    if (it != p.scalars.end() && fs::is_regular_file(base / it->second, ec))
      found.insert(normal(base / it->second));
  }
  std::vector<fs::path> files{normal(prefs)};
  for (const fs::path& f : found)
    if (f != files.front()) files.push_back(f);
  return files;
}

std::map<std::string, SourceLocation> definitions(const std::vector<fs::path>& files) {
  // A definition's header: optional modifiers, the kind, the name.
  static const std::regex grm(
      R"(^(\s*(?:(?:general|abstract)\s+)*(?:construction|schema|map|situation)\s+)([A-Za-z_][\w\-]*))");
  static const std::regex ont(R"(^(\s*\(\s*type\s+)([^\s()]+))");
  std::map<std::string, SourceLocation> out;
  for (const fs::path& f : files) {
    const std::string ext = f.extension().string();
    const std::regex* pattern = ext == ".grm" ? &grm : ext == ".ont" ? &ont : nullptr;
    if (!pattern) continue;
    std::ifstream in(f);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (!std::regex_search(line, m, *pattern)) continue;
      out.try_emplace(m[2].str(),
                      SourceLocation{f.string(), n, static_cast<int>(m[1].length()) + 1});
    }
  }
  return out;
}

std::uint64_t fingerprint(const std::vector<fs::path>& files) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over (size, mtime) of each file
  auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xff;
      h *= 1099511628211ULL;
    }
  };
  for (const fs::path& f : files) {
    std::error_code ec;
    const auto size = fs::file_size(f, ec);
    mix(ec ? 0 : size);
    const auto time = fs::last_write_time(f, ec);
    mix(ec ? 0 : static_cast<std::uint64_t>(time.time_since_epoch().count()));
  }
  return h;
}

}  // namespace construe::serve
