// The reply file reader (docs/replies.md). A line is `CLASS KEY [FEATURES] = TEXT`; the
// checks are those of docs/lint.md, `reply-*`.
#include "ecgc/replies.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string_view>
#include <tuple>

#include "construe/outcome_kinds.hpp"

namespace ecgc {
namespace {

namespace oc = construe::outcome;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

template <std::size_t N>
bool listed(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// "rank:five": a feature's name and one of its values, neither empty.
bool feature_key(std::string_view key) {
  const std::size_t colon = key.find(':');
  return colon != std::string_view::npos && colon > 0 && colon + 1 < key.size();
}

// A line taken apart; `error` says what is wrong with it.
struct Parsed {
  std::string_view entry_class, key;
  std::vector<std::string> features;
  std::string_view text;
  std::string error;
};

// Takes a quoted string or a word from the front of `s`.
std::string_view take_key(std::string_view& s) {
  if (!s.empty() && s.front() == '"') {
    const std::size_t close = s.find('"', 1);
    if (close == std::string_view::npos) return {};
    std::string_view key = s.substr(1, close - 1);
    s.remove_prefix(close + 1);
    return key;
  }
  const std::size_t end = s.find_first_of(" \t[=");
  std::string_view key = s.substr(0, end);
  s.remove_prefix(end == std::string_view::npos ? s.size() : end);
  return key;
}

Parsed parse_line(std::string_view line) {
  Parsed p;
  const std::size_t space = line.find_first_of(" \t");
  if (space == std::string_view::npos) {
    p.error = "a line is 'CLASS KEY [FEATURES] = TEXT'";
    return p;
  }
  p.entry_class = line.substr(0, space);
  std::string_view rest = trim(line.substr(space));
  p.key = take_key(rest);
  if (p.key.empty()) {
    p.error = "an entry needs a key after its class";
    return p;
  }
  rest = trim(rest);
  if (!rest.empty() && rest.front() == '[') {
    const std::size_t close = rest.find(']');
    if (close == std::string_view::npos) {
      p.error = "a '[' without its ']'";
      return p;
    }
    std::string_view list = rest.substr(1, close - 1);
    while (!list.empty()) {
      const std::size_t comma = list.find(',');
      std::string_view f = trim(list.substr(0, comma));
      if (!f.empty()) p.features.emplace_back(f);
      if (comma == std::string_view::npos) break;
      list.remove_prefix(comma + 1);
    }
    std::sort(p.features.begin(), p.features.end());
    rest = trim(rest.substr(close + 1));
  }
  if (rest.empty() || rest.front() != '=') {
    p.error = "an entry needs '=' and its text";
    return p;
  }
  p.text = trim(rest.substr(1));
  if (p.text.size() >= 2 && p.text.front() == '"' && p.text.back() == '"')
    p.text = p.text.substr(1, p.text.size() - 2);
  return p;
}

std::string joined(const std::vector<std::string>& features) {
  std::string out;
  for (const std::string& f : features)
    out += (out.empty() ? "" : ",") + f;
  return out;
}

class ReplyReader {
 public:
  ReplyReader(const Project& p, Diagnostics& d, FileId file)
      : project_(p), diags_(d), file_(file) {}

  std::vector<ReplyEntry> run() {
    const std::string_view text = project_.sources.text(file_);
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view raw = text.substr(pos, end - pos);
      const std::string_view line = trim(raw);
      span_ = Span{file_, static_cast<std::uint32_t>(pos + (line.data() - raw.data())),
                   static_cast<std::uint32_t>(pos + (line.data() - raw.data()) + line.size())};
      if (!line.empty() && line.front() != '#') read(line);
      if (end == text.size()) break;
      pos = end + 1;
    }
    check_features();
    check_complete();
    if (errors_ > 0) return {};
    return std::move(entries_);
  }

 private:
  void error(CheckRef check, std::string message) {
    ++errors_;
    diags_.report(check, span_, std::move(message));
  }

  void read(std::string_view line) {
    Parsed p = parse_line(line);
    if (!p.error.empty()) return error("reply-syntax", p.error);
    const auto cls = std::find(oc::kEntryClasses.begin(), oc::kEntryClasses.end(), p.entry_class);
    if (cls == oc::kEntryClasses.end()) {
      return error("reply-syntax", "unknown entry class '" + std::string(p.entry_class) + "'");
    }
    ReplyEntry e;
    e.entry_class = static_cast<std::uint32_t>(cls - oc::kEntryClasses.begin());
    e.key = std::string(p.key);
    e.features = joined(p.features);
    e.text = std::string(p.text);
    if (p.entry_class == "say" && !wording(e)) return;
    if (p.entry_class == "setting" && !listed(oc::kSettings, p.key))
      return error("reply-unknown-name", "no setting is called '" + e.key + "'");
    // An unknown task is reported once: the setting is given, only its value is wrong.
    if (p.entry_class == "setting" && p.key == "task") {
      if (listed(oc::kTasks, e.text)) {
        task_ = e.text;
      } else {
        error("reply-unknown-name",
              "no task is called '" + e.text + "' (known: " + known_tasks() + ")");
      }
    }
    if (p.entry_class == "list" && !listed(oc::kLists, p.key))
      return error("reply-unknown-name", "no list is called '" + e.key + "'");
    if (p.entry_class == "chat" && !listed(oc::kChatTexts, p.key))
      return error("reply-unknown-name", "no chat text is called '" + e.key + "'");
    if (p.entry_class == "feature" && !feature_key(p.key))
      return error("reply-syntax", "a feature entry's key is NAME:VALUE, e.g. 'rank:five'");
    if (p.entry_class == "gender") genders_.insert(e.text);
    const auto id = std::make_tuple(e.entry_class, e.key, e.features);
    if (!seen_.insert(id).second) {
      diags_.report("reply-duplicate", span_,
                    std::string(p.entry_class) + " " + e.key + " is given twice; the last wins");
      std::erase_if(entries_, [&](const ReplyEntry& old) {
        return std::make_tuple(old.entry_class, old.key, old.features) == id;
      });
    }
    uses_.push_back({p.features, span_});
    entries_.push_back(std::move(e));
  }

  // A "say" entry: a known kind, and only the slots (and forms) that kind carries.
  bool wording(ReplyEntry& e) {
    const auto kind = oc::kind_named(e.key);
    if (!kind) {
      error("reply-unknown-name", "no outcome kind is called '" + e.key + "'");
      return false;
    }
    e.kind = static_cast<std::uint32_t>(*kind);
    const oc::ParsedWording w = oc::parse_wording(e.text);
    if (!w.error.empty()) {
      error("reply-syntax", "the wording has " + w.error);
      return false;
    }
    for (const oc::WordingPiece& piece : w.pieces) {
      if (!piece.slot) continue;
      const auto slot = oc::slot_named(piece.text);
      if (!slot || !oc::has_slot(*kind, *slot)) {
        error("reply-unknown-slot", "outcome kind " + e.key + " has no slot '" + piece.text + "'");
        return false;
      }
      if (!oc::form_allowed(*slot, piece.form)) {
        error("reply-unknown-slot", "slot '" + piece.text + "' has no form '" + piece.form + "'");
        return false;
      }
    }
    if (e.features.empty()) worded_.insert(e.kind);
    return true;
  }

  // Features are the fixed ones, "last" (of a list), "vowel" (before a vowel) or a gender
  // some noun has; known only once the whole file is read.
  void check_features() {
    for (const auto& [features, where] : uses_) {
      for (const std::string& f : features) {
        if (listed(oc::kFixedFeatures, f) || f == "last" || f == "vowel" || genders_.count(f))
          continue;
        span_ = where;
        error("reply-unknown-feature", "'" + f + "' is no feature and no gender of this file");
      }
    }
  }

  void check_complete() {
    span_ = Span{file_, 0, 0};
    for (std::uint32_t k = 0; k < oc::kKindCount; ++k) {
      // Another task's kinds are never reported to this file's users.
      const std::string_view task = oc::kKinds[k].task;
      if (!task.empty() && task != task_) continue;
      if (!worded_.count(k)) {
        error("reply-missing-wording", "outcome kind " + std::string(oc::kKinds[k].name) +
                                           " has no wording without features");
      }
    }
    const auto has = [&](std::string_view cls, std::string_view key, std::string_view features) {
      return std::any_of(entries_.begin(), entries_.end(), [&](const ReplyEntry& e) {
        return oc::kEntryClasses[e.entry_class] == cls && e.key == key && e.features == features;
      });
    };
    for (std::string_view s : oc::kSettings) {
      if (!has("setting", s, ""))
        error("reply-missing-wording", "the file gives no setting " + std::string(s));
    }
    for (std::string_view c : oc::kChatTexts) {
      if (!has("chat", c, ""))
        error("reply-missing-wording", "the file gives no chat text " + std::string(c));
    }
    for (std::string_view l : oc::kLists) {
      if (!has("list", l, "") || !has("list", l, "last"))
        error("reply-missing-wording",
              "list " + std::string(l) + " needs a plain and a [last] entry");
    }
  }

  static std::string known_tasks() {
    std::string known;
    for (std::string_view t : oc::kTasks)
      known.append(known.empty() ? "" : ", ").append(t);
    return known;
  }

  const Project& project_;
  Diagnostics& diags_;
  FileId file_;
  Span span_{};
  int errors_ = 0;
  std::vector<ReplyEntry> entries_;
  std::set<std::tuple<std::uint32_t, std::string, std::string>> seen_;
  std::set<std::uint32_t> worded_;
  std::set<std::string> genders_;
  std::string task_;  // the setting task: whose outcome kinds the file words
  std::vector<std::pair<std::vector<std::string>, Span>> uses_;
};

}  // namespace

std::vector<ReplyEntry> compile_replies(const Project& project, const Grammar&,
                                        Diagnostics& diags) {
  if (!project.replies) return {};
  return ReplyReader(project, diags, *project.replies).run();
}

}  // namespace ecgc
