#include "construe/eval/snapshot.hpp"

#include "construe/eval/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace construe::eval {
namespace {

using json = nlohmann::json;
using Kind = corpus::Expectation::Kind;
namespace fs = std::filesystem;

// The order fields are listed in, so that a reader sees what was asked before how.
constexpr std::string_view kFieldOrder[] = {"predicate_type",
                                            "return_type",
                                            "kind",
                                            "action",
                                            "specific_wh",
                                            "type",
                                            "referent",
                                            "pronoun",
                                            "anaphoric_one",
                                            "color",
                                            "size",
                                            "degree",
                                            "number",
                                            "givenness",
                                            "relation",
                                            "heading",
                                            "distance",
                                            "units",
                                            "value",
                                            "speed",
                                            "x",
                                            "y"};

int rank(const std::string& key) {
  auto it = std::find(std::begin(kFieldOrder), std::end(kFieldOrder), key);
  return it == std::end(kFieldOrder) ? 1000 : static_cast<int>(it - std::begin(kFieldOrder));
}

bool is_default(const std::string& key, const json& v) {
  return (key == "givenness" && v == "definite") || (key == "number" && v == "singular") ||
         (key == "degree" && v == "positive") ||
         (key == "return_type" && (v == "error_descriptor" || v == "none"));
}

bool nested(const json& v) {
  if (v.is_object()) return true;
  return v.is_array() &&
         std::any_of(v.begin(), v.end(), [](const json& e) { return e.is_structured(); });
}

void leaves(const json& j, const std::string& ptr, const json& addressee,
            std::vector<std::string>& out) {
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      leaves(j[i], ptr + "/" + std::to_string(i), addressee, out);
    return;
  }
  if (!j.is_object()) {
    out.push_back("ntuple: " + ptr + " = " + j.dump());
    return;
  }
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it)
    keys.push_back(it.key());
  std::stable_sort(keys.begin(), keys.end(), [&](const std::string& a, const std::string& b) {
    return std::tuple(nested(j[a]), rank(a), a) < std::tuple(nested(j[b]), rank(b), b);
  });
  for (const std::string& key : keys) {
    const json& v = j[key];
    const std::string child = (json::json_pointer(ptr) / key).to_string();
    if (ptr.empty() && key == "utterance") continue;
    if (key == "protagonist" && !addressee.is_null() && v == addressee) continue;
    if (ptr.empty() && key == "addressee" && v.is_object()) {
      // Who is addressed is its name; the rest of the descriptor says the same again.
      for (const char* k : {"referent", "type"}) {
        if (v.contains(k)) {
          out.push_back("ntuple: " + child + "/" + k + " = " + v[k].dump());
          break;
        }
      }
      continue;
    }
    if (is_default(key, v)) continue;
    if (nested(v)) {
      leaves(v, child, addressee, out);
    } else {
      out.push_back("ntuple: " + child + " = " + v.dump());
    }
  }
}

std::string fixed2(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << (std::fabs(v) < 0.005 ? 0.0 : v);
  return s.str();
}

// world: lines for what moved during the turn.
std::vector<std::string> moved_lines(const Observation& o) {
  std::vector<std::string> out;
  for (const world::ObjectInfo& now : o.after) {
    for (const world::ObjectInfo& then : o.before) {
      if (then.name != now.name) continue;
      if (std::hypot(now.pose.x - then.pose.x, now.pose.y - then.pose.y) < 0.05) continue;
      out.push_back("world: " + now.name + " at " + fixed2(now.pose.x) + " " + fixed2(now.pose.y) +
                    " within 0.25");
    }
  }
  return out;
}

// The groups of generated lines, in the order new groups are appended to a turn.
enum Group { gAnalysis, gUnknown, gNtuple, gStatus, gReply, gWorld, gKept, kGroups };

Group group_of(Kind k) {
  switch (k) {
    case Kind::Analysis:
      return gAnalysis;
    case Kind::Unknown:
      return gUnknown;
    case Kind::NTuple:
      return gNtuple;
    case Kind::Status:
      return gStatus;
    case Kind::Reply:
      return gReply;
    default:
      return gKept;
  }
}

struct FileEdits {
  std::map<int, std::vector<std::string>> replace;  // 1-based line -> its new lines (empty: delete)
  std::map<int, std::vector<std::string>> after;    // lines inserted after a line
};

struct TurnPlan {
  std::array<std::vector<std::string>, kGroups> lines;
  std::array<bool, kGroups> regenerate{};
};

TurnPlan plan_turn(const corpus::Turn& turn, const Observation& o, const std::set<int>& failed,
                   const UpdateStages& stages) {
  TurnPlan p;
  p.regenerate[gAnalysis] = p.regenerate[gUnknown] = stages.analysis;
  p.regenerate[gNtuple] = stages.ntuple;
  p.lines[gAnalysis] = {"analysis: " + analysis_kind(o.analysis)};
  std::string unknown;
  for (std::uint32_t i : o.analysis.unknown_words)
    unknown += " " + o.analysis.tokens[i].text;
  if (!unknown.empty()) p.lines[gUnknown] = {"unknown:" + unknown};
  bool has_file = false, regex_holds = false, world_kept = false;
  for (const corpus::Expectation& e : turn.expect) {
    has_file = has_file || e.kind == Kind::NTupleFile;
    regex_holds = regex_holds || (e.kind == Kind::ReplyRegex && !failed.count(e.line));
    world_kept = world_kept || (e.kind == Kind::World && !failed.count(e.line));
  }
  const bool had_ntuple =
      std::any_of(turn.expect.begin(), turn.expect.end(),
                  [](const corpus::Expectation& e) { return e.kind == Kind::NTuple; });
  if (!has_file || had_ntuple) p.lines[gNtuple] = key_ntuple_lines(o.ntuple);
  if (o.solved && stages.solver) {
    p.regenerate[gStatus] = p.regenerate[gReply] = true;
    p.lines[gStatus] = {"status: " + o.status};
    if (!regex_holds) p.lines[gReply] = {"reply: " + o.reply};
  }
  if (o.solved && stages.world && !world_kept && o.status == "done")
    p.lines[gWorld] = moved_lines(o);
  return p;
}

// Edits for one turn; notes what was dropped.
void edit_turn(const corpus::Item& item, const corpus::Turn& turn, const TurnPlan& plan,
               const std::set<int>& failed, const UpdateStages& stages, FileEdits& edits,
               std::vector<std::string>& notes) {
  std::array<bool, kGroups> placed{};
  int anchor = turn.line;
  for (const corpus::Expectation& e : turn.expect) {
    anchor = std::max(anchor, e.line);
    const Group g = group_of(e.kind);
    if (g != gKept && plan.regenerate[g]) {
      // The group's new lines take the place of its first old line; the rest go.
      edits.replace[e.line] = placed[g] ? std::vector<std::string>{} : plan.lines[g];
      placed[g] = true;
      continue;
    }
    const bool droppable =
        ((e.kind == Kind::Fact || e.kind == Kind::Construction) && stages.semspec) ||
        (e.kind == Kind::ReplyRegex && stages.solver) || (e.kind == Kind::World && stages.world);
    if (droppable && failed.count(e.line)) {
      edits.replace[e.line] = {};
      notes.push_back(display_path(item.file) + ":" + std::to_string(e.line) +
                      ": dropped the failing " + std::string(key_of(e.kind)) + " " + e.text);
    }
  }
  std::vector<std::string>& tail = edits.after[anchor];
  for (int g = 0; g < gKept; ++g) {
    // New world: lines are only made when asked for; other groups only when regenerated.
    if (!placed[g] && (plan.regenerate[g] || g == gWorld)) {
      tail.insert(tail.end(), plan.lines[g].begin(), plan.lines[g].end());
    }
  }
}

Result<void, Error> write_lines(const std::string& path, const std::vector<std::string>& lines,
                                const FileEdits& edits) {
  const std::string tmp = path + ".update";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{"cannot write " + tmp};
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const int line = static_cast<int>(i) + 1;
      if (auto r = edits.replace.find(line); r != edits.replace.end()) {
        for (const std::string& l : r->second)
          out << l << '\n';
      } else {
        out << lines[i] << '\n';
      }
      if (auto a = edits.after.find(line); a != edits.after.end()) {
        for (const std::string& l : a->second)
          out << l << '\n';
      }
    }
    if (!out) return Error{"cannot write " + tmp};
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Error{"cannot replace " + path + ": " + ec.message()};
  return boost::outcome_v2::success();
}

Result<std::vector<std::string>, Error> read_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot read " + path};
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}

Result<void, Error> write_ntuple_files(const corpus::Item& item, const corpus::Turn& turn,
                                       const Observation& o) {
  for (const corpus::Expectation& e : turn.expect) {
    if (e.kind != Kind::NTupleFile) continue;
    fs::path path = fs::path(item.file).parent_path() / e.text;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << o.ntuple.dump(2) << '\n';
    if (!out) return Error{"cannot write " + path.string()};
  }
  return boost::outcome_v2::success();
}

}  // namespace

std::vector<std::string> key_ntuple_lines(const json& ntuple) {
  std::vector<std::string> out;
  leaves(ntuple, "",
         ntuple.is_object() && ntuple.contains("addressee") ? ntuple["addressee"] : json(), out);
  return out;
}

std::optional<UpdateStages> parse_update_stages(const std::string& text) {
  if (text == "all") return UpdateStages{};
  UpdateStages s{false, false, false, false, false};
  std::istringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    if (name == "analysis") {
      s.analysis = true;
    } else if (name == "semspec") {
      s.semspec = true;
    } else if (name == "ntuple") {
      s.ntuple = true;
    } else if (name == "solver") {
      s.solver = true;
    } else if (name == "world") {
      s.world = true;
    } else {
      return std::nullopt;
    }
  }
  return s;
}

Result<UpdateReport, Error> update_corpus(const std::vector<const corpus::Item*>& items,
                                          const std::vector<const ItemRun*>& runs,
                                          const UpdateStages& stages) {
  UpdateReport report;
  std::map<std::string, FileEdits> by_file;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const corpus::Item& item = *items[i];
    const ItemRun& run = *runs[i];
    const std::string where =
        display_path(item.file) + ":" + std::to_string(item.line) + ": " + item.name;
    if (item.skip || item.expected_failure) {
      report.notes.push_back(where + ": left alone (" +
                             std::string(item.skip ? ":skip" : ":expected-failure") + ")");
      continue;
    }
    if (run.turns.size() != item.turns.size() || run.failed_lines.size() != item.turns.size()) {
      report.notes.push_back(where + ": left alone: " + run.record.why);
      continue;
    }
    FileEdits& edits = by_file[item.file];
    for (std::size_t t = 0; t < item.turns.size(); ++t) {
      const std::set<int> failed(run.failed_lines[t].begin(), run.failed_lines[t].end());
      edit_turn(item, item.turns[t], plan_turn(item.turns[t], run.turns[t], failed, stages), failed,
                stages, edits, report.notes);
      if (!stages.ntuple) continue;
      if (auto w = write_ntuple_files(item, item.turns[t], run.turns[t]); !w) return w.error();
    }
    ++report.items;
  }
  for (const auto& [file, edits] : by_file) {
    auto lines = read_lines(file);
    if (!lines) return lines.error();
    if (auto w = write_lines(file, lines.value(), edits); !w) return w.error();
    ++report.files;
  }
  return report;
}

}  // namespace construe::eval
