// `.prefs` files (ecg-language.md section 8.1), read line by line with the ICSI reader's rules
// in its order: `include` anywhere in a line, `::==` opens a block, `;` closes it, then `"`
// is deleted and `KEY = VALUE` is a setting (even inside a block), and what is left inside a
// recognised block is a list item. Whatever the ICSI reader misreads is reported as a
// warning; what makes it stop is an error. Values are checked by the loader (load.cpp).
#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>

#include "ecgc/parse.hpp"
#include "parse_text_files.hpp"

namespace ecgc {
namespace {

using text_files::FileReporter;
using text_files::in_quotes;
namespace fs = std::filesystem;

constexpr std::array<std::string_view, 8> kListKeys{
    "GRAMMAR_PATHS",     "IMPORT_PATHS", "ONTOLOGY_PATHS",  "GRAMMAR_PARAMS_PATHS",
    "EXAMPLE_SENTENCES", "TOKEN_PATH",   "MORPHOLOGY_PATH", "PACKAGE_NAME",
};

// Every scalar key the ICSI preferences class declares (section 8.2), used or not, and
// Construe's own TEMPLATE_PATH (docs/templates.md) and REPLY_PATH (docs/replies.md), which
// the ICSI tools ignore.
constexpr std::array<std::string_view, 31> kScalarKeys{
    "TEMPLATE_PATH",
    "REPLY_PATH",
    "GRAMMAR_EXTENSIONS",
    "ONTOLOGY_EXTENSIONS",
    "ONTOLOGY_TYPE",
    "ONTOLOGY_NAMESPACE",
    "FILE_ENCODING",
    "BASE",
    "TABLE_PATH",
    "MAPPING_PATH",
    "ROBUST",
    "BEAM_SIZE",
    "BEAM_WIDTH",
    "VARIABLE_BEAM",
    "NUM_ANALYSES_RETURNED",
    "MULTI_ROOT_PENALTY",
    "DEFAULT_OMISSION_PROB",
    "DEFAULT_NONLOCAL_PROB",
    "DEBUG",
    "ANALYZE_IN_CONTEXT",
    "TEST_SENTENCES",
    "GRAMMAR_PARAMS_CXN_EXTENSION",
    "GRAMMAR_PARAMS_SEM_EXTENSION",
    "GRAMMAR_PARAMS_LOCALITY_EXTENSION",
    "GRAMMAR_PARAMS_NGRAM_EXTENSION",
    "GRAMMAR_PARAMS_TYPE",
    "GRAMMAR_PARAMS_USE_CFGBACKOFF",
    "PARSER_SETTINGS",
    "RD_NAME",
    "RESOLVED_REFERENT_ROLE_NAME",
    "ONTOLOGICAL_CATEGORY_ROLE_NAME",
};

bool is_list_key(std::string_view key) {
  return std::find(kListKeys.begin(), kListKeys.end(), key) != kListKeys.end();
}
bool is_scalar_key(std::string_view key) {
  return std::find(kScalarKeys.begin(), kScalarKeys.end(), key) != kScalarKeys.end();
}

constexpr int kMaxIncludeDepth = 16;

std::string without_quotes(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c != '"') out += c;
  }
  return out;
}

// `//` written as if it were a comment marker (prefs files have none).
bool looks_commented(std::string_view s) {
  return s.starts_with("//");
}

// The block being read in one file.
struct OpenBlock {
  std::string key;
  Span span;                        // the `KEY ::==` line
  std::optional<std::size_t> list;  // index into Prefs::lists; none: the lines are ignored
};

class PrefsReader {
 public:
  PrefsReader(SourceManager& sources, Diagnostics& diags, ast::Prefs& prefs)
      : sources_(sources), diags_(diags), prefs_(prefs) {}

  void read_prefs_file(FileId file, int depth) {
    stack_.push_back(canonical(sources_.path(file)));
    FileReporter out(file, sources_.text(file), diags_);
    if (out.check_not_binary()) {
      out.check_bom();
      std::optional<OpenBlock> block;
      text_files::LineReader lines(out.text());
      text_files::Line line;
      while (lines.next(line))
        read_line(out, text_files::trim(line.text), block, depth);
      if (block) {
        out.report("prefs-syntax", block->span,
                   "the " + block->key + " block is never closed with a ';' line");
      }
    }
    stack_.pop_back();
  }

 private:
  void read_line(FileReporter& out, std::string_view line, std::optional<OpenBlock>& block,
                 int depth) {
    if (line.empty()) return;
    if (!out.check_utf8(line)) return;
    if (text_files::contains(line, "include")) {
      include(out, line, depth);
    } else if (text_files::contains(line, "::==")) {
      open_block(out, line, block);
    } else if (text_files::contains(line, ";")) {
      close_block(out, line, block);
    } else if (text_files::contains(line, "=")) {
      setting(out, line, block);
    } else if (block && block->list) {
      list_item(out, line, *block);
    } else if (!block && !looks_commented(line)) {
      out.report("ignored-prefs-line", line,
                 "a line outside any block that is neither a setting nor a block; the ICSI "
                 "reader ignores it");
    }
  }

  // `include PATH`: the second word, whatever the first one is.
  void include(FileReporter& out, std::string_view line, int depth) {
    std::vector<std::string_view> words;
    text_files::split_words(line, words);
    bool proper = words.front() == "include";
    if (words.size() < 2) {
      out.report("prefs-syntax", line,
                 proper ? "'include' without a file name"
                        : "this line contains 'include', so the ICSI reader takes it as an "
                          "include directive, and there is no file name after it");
      return;
    }
    std::string_view path = words[1];
    if (!proper) {
      out.report("ignored-prefs-line", line,
                 "this line contains 'include', so the ICSI reader takes it as an include of " +
                     in_quotes(path) + " (its second word), not as what it says");
    } else if (words.size() > 2) {
      out.report("ignored-prefs-line", words[2],
                 "only the first word after 'include' is read; the rest of the line is ignored");
    }
    fs::path resolved =
        (fs::path(sources_.path(out.file())).parent_path() / fs::path(path)).lexically_normal();
    std::string text;
    if (!read_file(resolved.string(), text)) {
      out.report("missing-file", path,
                 "included prefs file " + resolved.string() + " does not exist or cannot be read");
      return;
    }
    std::string key = canonical(resolved.string());
    if (std::find(stack_.begin(), stack_.end(), key) != stack_.end()) {
      out.report("prefs-syntax", path,
                 "include cycle: " + in_quotes(path) +
                     " is already being read (the ICSI reader never stops)");
      return;
    }
    if (depth + 1 > kMaxIncludeDepth) {
      out.report("prefs-syntax", path,
                 "includes nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
      return;
    }
    FileId included = sources_.add(resolved.string(), std::move(text));
    prefs_.included_files.push_back(included);
    if (!text_files::check_line_lengths(included, sources_, diags_)) return;
    read_prefs_file(included, depth + 1);
  }

  void open_block(FileReporter& out, std::string_view line, std::optional<OpenBlock>& block) {
    std::size_t at = line.find("::==");
    std::string_view key = text_files::trim(line.substr(0, at));
    std::string_view rest = text_files::trim(line.substr(at + 4));
    if (block) {
      Diagnostic* d = out.report(
          "prefs-syntax", line,
          "a block opened inside the " + block->key + " block; close that one with ';' first");
      if (d) d->notes.push_back(Note{block->span, "the open block"});
    }
    if (!rest.empty()) {
      out.report("ignored-prefs-line", rest,
                 "text after '::==' is ignored; put each list item on a line of its own");
    }
    block = OpenBlock{std::string(key), out.span(line), std::nullopt};
    if (is_list_key(key)) {
      block->list = list_for(out, key, block->span);
    } else if (is_scalar_key(key)) {
      out.report("ignored-prefs-line", key,
                 std::string(key) +
                     " is a single setting, not a list: this block has no "
                     "effect; write " +
                     std::string(key) + " = VALUE");
    } else if (!looks_commented(key)) {
      out.report(
          "ignored-prefs-line", key.empty() ? line : key,
          (key.empty() ? std::string("a block without a name") : "unknown list " + in_quotes(key)) +
              ": the lines of this block are ignored");
    }
    if (!block->list)
      prefs_.ignored_blocks.push_back(ast::PrefsItem{std::string(key), out.span(line)});
  }

  std::size_t list_for(FileReporter& out, std::string_view key, Span span) {
    for (std::size_t i = 0; i < prefs_.lists.size(); ++i) {
      if (prefs_.lists[i].first != key) continue;
      Diagnostic* d = out.report("prefs-repeated-setting", span,
                                 "the " + std::string(key) +
                                     " list is given again; its items are added to the "
                                     "earlier ones");
      if (d) d->notes.push_back(Note{list_spans_[std::string(key)], "first given here"});
      return i;
    }
    list_spans_[std::string(key)] = span;
    prefs_.lists.emplace_back(std::string(key), std::vector<ast::PrefsItem>{});
    return prefs_.lists.size() - 1;
  }

  // `;` closes the block; everything else on that line is lost.
  void close_block(FileReporter& out, std::string_view line, std::optional<OpenBlock>& block) {
    if (!block) {
      out.report("prefs-syntax", line,
                 "';' with no open block (the ICSI reader stops here: 'Unexpected semi-colon')");
      return;
    }
    std::string_view rest = line;
    if (looks_commented(rest)) rest.remove_prefix(2);
    rest = text_files::trim(rest);
    if (block->list && rest != ";") {
      out.report(
          "ignored-prefs-line", line,
          "this line contains ';', so it only closes the " + block->key +
              " block; the rest of it is not read" +
              (block->key == "EXAMPLE_SENTENCES" ? " (an example sentence cannot hold ';')" : ""));
    }
    block.reset();
  }

  void setting(FileReporter& out, std::string_view line, const std::optional<OpenBlock>& block) {
    std::size_t first = line.find('=');
    std::size_t second = line.find('=', first + 1);
    std::string_view key_text = text_files::trim(line.substr(0, first));
    std::string_view value_text = text_files::trim(
        line.substr(first + 1, second == std::string_view::npos ? second : second - first - 1));
    std::string key = without_quotes(key_text);
    bool known = is_scalar_key(key);
    if (!explain_setting_misread(out, line, key, known, block)) return;
    if (second != std::string_view::npos) {
      out.report("ignored-prefs-line", line.substr(second),
                 "the value of " + key + " ends at the second '='; the rest is ignored");
    }
    ast::PrefsSetting s;
    s.key = key;
    s.value = without_quotes(value_text);
    s.span = out.span(line);
    s.key_span = out.span(key_text.empty() ? line.substr(0, 0) : key_text);
    s.value_span = out.span(value_text.empty() ? line.substr(first + 1, 0) : value_text);
    note_repeat(out, s);
    prefs_.settings.push_back(std::move(s));
  }

  // Reports the ways a line with '=' is misread; false when the setting has no effect.
  bool explain_setting_misread(FileReporter& out, std::string_view line, const std::string& key,
                               bool known, const std::optional<OpenBlock>& block) {
    if (block && block->list) {
      out.report("ignored-prefs-line", line,
                 "this line contains '=', so the ICSI reader takes it as a setting of " +
                     in_quotes(key) + ", not as an item of the " + block->key + " list" +
                     (known ? "" : "; it is lost"));
      return known;
    }
    if (is_list_key(key)) {
      out.report("ignored-prefs-line", line,
                 key + " is a list: '" + key + " = ...' has no effect; write " + key +
                     " ::== with one item a line and a closing ';'");
      return false;
    }
    if (!known) {
      if (!block && !looks_commented(key)) {
        out.report("ignored-prefs-line", line.substr(0, line.find('=')),
                   "unknown setting " + in_quotes(key) + "; the line has no effect");
      }
      return false;
    }
    if (block) {
      out.report("ignored-prefs-line", line,
                 "this setting takes effect although it is inside the ignored " +
                     in_quotes(block->key) + " block (prefs files have no comments)");
    }
    return true;
  }

  void note_repeat(FileReporter& out, const ast::PrefsSetting& s) {
    const ast::PrefsSetting* earlier = prefs_.setting(s.key);
    if (!earlier) return;
    Diagnostic* d = out.report("prefs-repeated-setting", s.key_span,
                               s.key + " is set again (to " + in_quotes(s.value) + ", after " +
                                   in_quotes(earlier->value) + "); the last setting wins");
    if (d) d->notes.push_back(Note{earlier->span, "set here before"});
  }

  void list_item(FileReporter& out, std::string_view line, const OpenBlock& block) {
    if (looks_commented(line)) {
      out.report("ignored-prefs-line", line,
                 "prefs files have no comments: this line is read as the " + block.key + " item " +
                     in_quotes(without_quotes(line)));
    }
    prefs_.lists[*block.list].second.push_back(
        ast::PrefsItem{without_quotes(line), out.span(line)});
  }

  static std::string canonical(std::string_view path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::path(path), ec);
    return ec ? std::string(path) : p.string();
  }

  SourceManager& sources_;
  Diagnostics& diags_;
  ast::Prefs& prefs_;
  std::vector<std::string> stack_;  // files being read, for include cycles
  std::unordered_map<std::string, Span> list_spans_;
};

}  // namespace

const ast::PrefsSetting* ast::Prefs::setting(std::string_view key) const {
  for (auto it = settings.rbegin(); it != settings.rend(); ++it) {
    if (it->key == key) return &*it;
  }
  return nullptr;
}

const std::vector<ast::PrefsItem>* ast::Prefs::list(std::string_view key) const {
  for (const auto& [name, items] : lists) {
    if (name == key) return &items;
  }
  return nullptr;
}

ast::Prefs parse_prefs(FileId file, SourceManager& sources, Diagnostics& diags) {
  ast::Prefs prefs;
  prefs.file = file;
  PrefsReader(sources, diags, prefs).read_prefs_file(file, 0);
  fs::path dir = fs::path(sources.path(file)).parent_path();
  prefs.base_dir = dir.empty() ? std::string(".") : dir.string();
  if (const ast::PrefsSetting* base = prefs.setting("BASE"); base && !base->value.empty()) {
    prefs.base_dir = (dir / fs::path(base->value)).lexically_normal().string();
  }
  return prefs;
}

}  // namespace ecgc
