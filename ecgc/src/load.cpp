// Loading a project from its prefs file (ecg-language.md sections 1, 4.10, 5.4, 8.2): the
// grammar files of every IMPORT_PATHS group, the ontology, tokens, word forms, the inflection
// table and the mappings, plus the analyzer parameters. Every path the prefs file names is
// checked, and a missing one is reported at the prefs line that names it.
#include "ecgc/load.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

#include "ecgc/parse.hpp"
#include "parse_text_files.hpp"

namespace ecgc {
namespace {

namespace fs = std::filesystem;
using text_files::in_quotes;

const std::vector<std::string> kDefaultGrammarExtensions{"ecg", "cxn", "sch", "grm"};
const std::vector<std::string> kDefaultOntologyExtensions{"def", "inst", "ont"};

bool ends_with_any(const std::string& name, const std::vector<std::string>& suffixes) {
  return std::any_of(suffixes.begin(), suffixes.end(),
                     [&](const std::string& s) { return name.ends_with(s); });
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// A file found under a prefs item, with that item for diagnostics.
struct FoundFile {
  fs::path path;
  Span named_by;
};

// Walks folders in the documented order (load.hpp): at each level the files sorted by name,
// then the subfolders sorted by name. Folders reached twice (through links) are walked once.
class FileCollector {
 public:
  FileCollector(Diagnostics& diags, const std::vector<std::string>& suffixes)
      : diags_(diags), suffixes_(suffixes) {}

  // False when `root` does not exist (the caller reports it).
  bool collect(const fs::path& root, Span named_by, std::vector<FoundFile>& out) {
    std::error_code ec;
    fs::file_status st = fs::status(root, ec);
    if (ec || !fs::exists(st)) return false;
    if (fs::is_directory(st)) {
      walk(root, named_by, out);
    } else if (ends_with_any(root.filename().string(), suffixes_)) {
      out.push_back(FoundFile{root, named_by});
    }
    return true;
  }

 private:
  void walk(const fs::path& dir, Span named_by, std::vector<FoundFile>& out) {
    std::error_code ec;
    fs::path key = fs::weakly_canonical(dir, ec);
    if (!visited_.insert(ec ? dir.string() : key.string()).second) return;
    std::vector<fs::path> files;
    std::vector<fs::path> dirs;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code entry_ec;
      if (it->is_directory(entry_ec)) {
        dirs.push_back(it->path());
      } else if (ends_with_any(it->path().filename().string(), suffixes_)) {
        files.push_back(it->path());
      }
    }
    if (ec) {
      diags_.report("missing-file", named_by,
                    "cannot list the folder " + dir.string() + ": " + ec.message());
    }
    auto by_name = [](const fs::path& a, const fs::path& b) {
      return a.filename().string() < b.filename().string();
    };
    std::sort(files.begin(), files.end(), by_name);
    std::sort(dirs.begin(), dirs.end(), by_name);
    for (const fs::path& f : files)
      out.push_back(FoundFile{f, named_by});
    for (const fs::path& d : dirs)
      walk(d, named_by, out);
  }

  Diagnostics& diags_;
  const std::vector<std::string>& suffixes_;
  std::set<std::string> visited_;
};

// ---- setting values ----------------------------------------------------------------------

// Java's Integer.parseInt: an optional sign and decimal digits.
std::optional<int> parse_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  int value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// Java's Double.parseDouble, for the finite values a prefs file can sensibly hold.
std::optional<double> parse_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (!s.empty() && std::string_view("dDfF").find(s.back()) != std::string_view::npos) {
    s.remove_suffix(1);
  }
  double value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

class ParameterReader {
 public:
  ParameterReader(const ast::Prefs& prefs, Diagnostics& diags) : prefs_(prefs), diags_(diags) {}

  Parameters read() {
    Parameters p;
    read_bool("ROBUST", p.robust);
    read_bool("VARIABLE_BEAM", p.variable_beam);
    read_bool("ANALYZE_IN_CONTEXT", p.analyze_in_context);
    bool debug = false;
    read_bool("DEBUG", debug);
    read_int("BEAM_SIZE", p.beam_size, 1);
    read_int("BEAM_WIDTH", p.beam_width, std::nullopt);
    read_int("NUM_ANALYSES_RETURNED", p.num_analyses, 1);
    double penalty = p.multi_root_penalty;
    if (read_double("MULTI_ROOT_PENALTY", penalty)) p.multi_root_penalty = -std::fabs(penalty);
    double omission = 0;
    if (read_double("DEFAULT_OMISSION_PROB", omission)) {
      if (omission < 0 || omission > 1) {
        bad("DEFAULT_OMISSION_PROB", "is a probability: a number from 0 to 1");
      } else {
        p.default_omission_prob = omission;
      }
    }
    check_unsupported();
    return p;
  }

 private:
  void bad(std::string_view key, std::string what) {
    const ast::PrefsSetting* s = prefs_.setting(key);
    diags_.report("prefs-bad-value", s->value_span,
                  std::string(key) + " " + what + "; found " + in_quotes(s->value));
  }

  void read_bool(std::string_view key, bool& out) {
    const ast::PrefsSetting* s = prefs_.setting(key);
    if (!s) return;
    if (iequals(s->value, "true")) {
      out = true;
    } else if (iequals(s->value, "false")) {
      out = false;
    } else {
      out = false;
      bad(key, "is TRUE or FALSE (the ICSI tools read anything else as FALSE)");
    }
  }

  void read_int(std::string_view key, int& out, std::optional<int> minimum) {
    const ast::PrefsSetting* s = prefs_.setting(key);
    if (!s) return;
    std::optional<int> v = parse_int(s->value);
    if (!v) {
      bad(key, "is a whole number (a malformed number stops the ICSI analyzer)");
    } else if (minimum && *v < *minimum) {
      bad(key, "must be at least " + std::to_string(*minimum));
    } else {
      out = *v;
    }
  }

  bool read_double(std::string_view key, double& out) {
    const ast::PrefsSetting* s = prefs_.setting(key);
    if (!s) return false;
    std::optional<double> v = parse_double(s->value);
    if (!v) {
      bad(key, "is a number (a malformed number stops the ICSI analyzer)");
      return false;
    }
    out = *v;
    return true;
  }

  void check_unsupported() {
    if (const ast::PrefsSetting* s = prefs_.setting("ONTOLOGY_TYPE");
        s && iequals(s->value, "owl")) {
      bad("ONTOLOGY_TYPE", "selects an OWL ontology, which ecgc does not read");
    }
    if (const ast::PrefsSetting* s = prefs_.setting("FILE_ENCODING");
        s && !iequals(s->value, "utf-8") && !iequals(s->value, "utf8")) {
      bad("FILE_ENCODING", "must be UTF-8: ecgc reads UTF-8 only");
    }
  }

  const ast::Prefs& prefs_;
  Diagnostics& diags_;
};

// ---- the loader --------------------------------------------------------------------------

class ProjectLoader {
 public:
  ProjectLoader(Project& project, Diagnostics& diags) : p_(project), diags_(diags) {}

  void run() {
    const ast::Prefs& prefs = *p_.prefs;
    p_.base_dir = prefs.base_dir;
    p_.parameters = ParameterReader(prefs, diags_).read();
    load_grammar_groups();
    load_ontologies();
    for (const FoundFile& f : listed_files("TOKEN_PATH")) {
      if (auto id = add_file(f)) p_.tokens.push_back(parse_tokens(*id, p_.sources, diags_));
    }
    for (const FoundFile& f : listed_files("MORPHOLOGY_PATH")) {
      if (auto id = add_file(f)) {
        p_.morphologies.push_back(parse_morph_dictionary(*id, p_.sources, diags_));
      }
    }
    load_table();
    if (auto f = scalar_file("MAPPING_PATH")) {
      if (auto id = add_file(*f)) p_.mappings = parse_mappings(*id, p_.sources, diags_);
    }
    // Construe's extension: the n-tuple templates (docs/templates.md), read as text here
    // and parsed by the template compiler.
    if (auto f = scalar_file("TEMPLATE_PATH")) {
      if (auto id = add_file(*f)) p_.templates = *id;
    }
    // And the words of the robot's replies (docs/replies.md).
    if (auto f = scalar_file("REPLY_PATH")) {
      if (auto id = add_file(*f)) p_.replies = *id;
    }
    for (const ast::PrefsItem* item : items("PACKAGE_NAME")) {
      p_.package_names.push_back(item->text);
      p_.package_name_spans.push_back(item->span);
    }
    for (const ast::PrefsItem* item : items("EXAMPLE_SENTENCES")) {
      p_.example_sentences.push_back(item->text);
    }
  }

 private:
  const ast::Prefs& prefs() const { return *p_.prefs; }

  std::vector<const ast::PrefsItem*> items(std::string_view key) const {
    std::vector<const ast::PrefsItem*> out;
    if (const auto* list = prefs().list(key)) {
      for (const ast::PrefsItem& item : *list)
        out.push_back(&item);
    }
    return out;
  }

  // List items of an included prefs file are relative to that file's folder (section 8.1).
  fs::path resolve(const std::string& text, FileId written_in) const {
    fs::path base = written_in == prefs().file
                        ? fs::path(p_.base_dir)
                        : fs::path(p_.sources.path(written_in)).parent_path();
    return (base / fs::path(text)).lexically_normal();
  }

  std::optional<FileId> add_file(const FoundFile& f) {
    std::string text, why;
    if (!read_file(f.path.string(), text, why)) {
      diags_.report("missing-file", f.named_by, "cannot read " + f.path.string() + ": " + why);
      return std::nullopt;
    }
    FileId id = p_.sources.add(f.path.string(), std::move(text));
    if (!text_files::check_line_lengths(id, p_.sources, diags_)) return std::nullopt;
    return id;
  }

  std::vector<std::string> suffixes(std::string_view key,
                                    const std::vector<std::string>& fallback) {
    const ast::PrefsSetting* s = prefs().setting(key);
    if (!s) return fallback;
    std::vector<std::string_view> words;
    text_files::split_words(s->value, words);
    if (words.empty()) {
      diags_.report("prefs-bad-value", s->value_span,
                    std::string(key) + " is empty; the defaults apply");
      return fallback;
    }
    return {words.begin(), words.end()};
  }

  // Files named one per item (TOKEN_PATH, MORPHOLOGY_PATH): a folder is not walked.
  std::vector<FoundFile> listed_files(std::string_view key) {
    std::vector<FoundFile> out;
    for (const ast::PrefsItem* item : items(key)) {
      fs::path path = resolve(item->text, item->span.file);
      std::error_code ec;
      if (!fs::exists(path, ec)) {
        report_missing(path, item->text, item->span);
      } else if (fs::is_directory(path, ec)) {
        diags_.report("prefs-bad-value", item->span,
                      path.string() + " is a folder; " + std::string(key) + " lists files");
      } else {
        out.push_back(FoundFile{path, item->span});
      }
    }
    return out;
  }

  std::optional<FoundFile> scalar_file(std::string_view key) {
    const ast::PrefsSetting* s = prefs().setting(key);
    if (!s || s->value.empty()) return std::nullopt;
    fs::path path = resolve(s->value, prefs().file);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      report_missing(path, s->value, s->value_span);
      return std::nullopt;
    }
    return FoundFile{path, s->value_span};
  }

  void report_missing(const fs::path& path, std::string_view written, Span where) {
    std::error_code ec, link_ec;
    (void)fs::status(path, ec);
    if (ec && fs::exists(fs::symlink_status(path, link_ec))) {
      // A link that loops or leads nowhere: say so rather than "does not exist".
      diags_.report("missing-file", where,
                    path.string() + " is a symbolic link that cannot be followed: " + ec.message());
      return;
    }
    std::string message = path.string() + " does not exist";
    if (written.starts_with("//")) message += " (prefs files have no comments)";
    diags_.report("missing-file", where, std::move(message));
  }

  void load_table() {
    const ast::PrefsSetting* s = prefs().setting("TABLE_PATH");
    if (!s || s->value.empty()) {
      diags_.report("missing-table-path", s ? s->value_span : Span{prefs().file, 0, 0},
                    "no TABLE_PATH: the ICSI analyzer needs an inflection table; add "
                    "'TABLE_PATH = path/to/table.morph'");
      return;
    }
    if (auto f = scalar_file("TABLE_PATH")) {
      if (auto id = add_file(*f)) p_.inflections = parse_inflection_table(*id, p_.sources, diags_);
    }
  }

  void load_grammar_groups() {
    std::vector<std::string> exts = suffixes("GRAMMAR_EXTENSIONS", kDefaultGrammarExtensions);
    std::vector<const ast::PrefsItem*> paths = items("IMPORT_PATHS");
    if (paths.empty()) {
      diags_.report("empty-import-path", Span{prefs().file, 0, 0},
                    "no IMPORT_PATHS: the grammar is empty");
    }
    for (const ast::PrefsItem* item : paths) {
      fs::path root = resolve(item->text, item->span.file);
      std::vector<FoundFile> found;
      FileCollector collector(diags_, exts);
      if (!collector.collect(root, item->span, found)) {
        report_missing(root, item->text, item->span);
        continue;
      }
      if (found.empty()) {
        diags_.report("empty-import-path", item->span,
                      root.string() + " holds no file ending in one of the GRAMMAR_EXTENSIONS");
      }
      ImportGroup group;
      group.path = root.string();
      group.prefs_span = item->span;
      std::string package = "global";  // carried from file to file within the group
      for (const FoundFile& f : found) {
        if (auto id = add_file(f)) {
          group.files.push_back(parse_grammar(*id, p_.sources, diags_, package));
        }
      }
      p_.groups.push_back(std::move(group));
    }
  }

  // Section 5.4: one file is read as it is; of several, only those ending in '.' and the
  // third ONTOLOGY_EXTENSIONS entry, as one concatenation without their DEFS:/INSTS: lines.
  void load_ontologies() {
    std::vector<std::string> exts = suffixes("ONTOLOGY_EXTENSIONS", kDefaultOntologyExtensions);
    std::vector<FoundFile> found;
    FileCollector collector(diags_, exts);
    for (const ast::PrefsItem* item : items("ONTOLOGY_PATHS")) {
      fs::path root = resolve(item->text, item->span.file);
      std::size_t before = found.size();
      if (!collector.collect(root, item->span, found)) {
        report_missing(root, item->text, item->span);
        p_.ontology_unread = true;
      } else if (found.size() == before && !fs::is_directory(root)) {
        diags_.report("ignored-ontology-file", item->span,
                      root.string() +
                          " is not read: its name ends with none of the "
                          "ONTOLOGY_EXTENSIONS");
      }
    }
    if (found.size() == 1) {
      if (auto id = add_file(found.front())) {
        p_.ontologies.push_back(parse_ontology(*id, p_.sources, diags_, false));
      } else {
        p_.ontology_unread = true;
      }
      return;
    }
    std::string combined_suffix = "." + third_ontology_extension(exts);
    for (const FoundFile& f : found) {
      if (!f.path.filename().string().ends_with(combined_suffix)) {
        diags_.report("ignored-ontology-file", f.named_by,
                      f.path.string() +
                          " is not read: of several ontology files the ICSI "
                          "loader reads only those ending in " +
                          combined_suffix);
        continue;
      }
      if (auto id = add_file(f)) {
        p_.ontologies.push_back(parse_ontology(*id, p_.sources, diags_, true));
      } else {
        p_.ontology_unread = true;
      }
    }
  }

  std::string third_ontology_extension(const std::vector<std::string>& exts) {
    if (exts.size() >= 3) return exts[2];
    const ast::PrefsSetting* s = prefs().setting("ONTOLOGY_EXTENSIONS");
    diags_.report("prefs-bad-value", s->value_span,
                  "ONTOLOGY_EXTENSIONS needs three entries: with several ontology files the "
                  "third one selects the files read; 'ont' is used");
    return "ont";
  }

  Project& p_;
  Diagnostics& diags_;
};

}  // namespace

std::optional<Project> load_project(const std::string& prefs_path, Diagnostics& diags) {
  std::string text;
  if (!read_file(prefs_path, text)) return std::nullopt;
  std::optional<Project> project(std::in_place);
  // Normal paths (no `..`, no `./`), like the files the prefs file names: diagnostics are
  // sorted by path, and `a/../b.prefs` would sort apart from the files beside it.
  FileId file =
      project->sources.add(fs::path(prefs_path).lexically_normal().string(), std::move(text));
  // A prefs file that is not read leaves an empty project: the one error says why.
  if (!text_files::check_line_lengths(file, project->sources, diags)) return project;
  project->prefs = parse_prefs(file, project->sources, diags);
  ProjectLoader(*project, diags).run();
  return project;
}

std::optional<Project> load_single_file(const std::string& grm_path, Diagnostics& diags) {
  std::string text;
  if (!read_file(grm_path, text)) return std::nullopt;
  std::optional<Project> project(std::in_place);
  fs::path dir = fs::path(grm_path).parent_path();
  project->base_dir = dir.empty() ? std::string(".") : dir.string();
  FileId file = project->sources.add(grm_path, std::move(text));
  if (!text_files::check_line_lengths(file, project->sources, diags)) return project;
  ImportGroup group;
  group.path = grm_path;
  std::string package = "global";
  group.files.push_back(parse_grammar(file, project->sources, diags, package));
  project->groups.push_back(std::move(group));
  return project;
}

}  // namespace ecgc
