#include "construe/dialog/explain.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace construe::dialog {

namespace {

std::string words_of(const AnalysisResult& r, std::uint32_t begin, std::uint32_t end) {
  std::string w;
  for (std::uint32_t i = begin; i < end && i < r.tokens.size(); ++i) {
    w += (i > begin ? " " : "") + r.tokens[i].text;
  }
  return w;
}

void tree_lines(std::ostream& o, const Table& t, const reply::Replies& words,
                const AnalysisResult& r, const Analysis& a, std::uint32_t node, int depth) {
  const ConstructNode& n = a.tree[node];
  o << std::string(2 * static_cast<std::size_t>(depth) + 2, ' ');
  if (!n.role.empty()) o << n.role << ": ";
  o << t.construction_name(n.construction) << " [" << n.begin << "," << n.end << ") \""
    << words_of(r, n.begin, n.end) << '"';
  if (n.candidate >= 0) {
    const LexicalCandidate& c = r.candidates[static_cast<std::size_t>(n.candidate)];
    if (c.unknown) o << ' ' << chat_text(words, "tree_unknown_word");
    if (!c.value.empty()) o << " = " << c.value;
  }
  if (!n.omitted.empty()) {
    std::string omitted;
    for (const std::string& s : n.omitted)
      omitted += (omitted.empty() ? "" : " ") + s;
    o << ' ' << chat_text(words, "tree_left_out", {{"words", omitted}});
  }
  o << '\n';
  for (std::uint32_t c : n.children)
    tree_lines(o, t, words, r, a, c, depth + 1);
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits,
                std::abs(v) < 0.5 * std::pow(10, -digits) ? 0.0 : v);
  return buf;
}

// The type a schema declares for one of its roles, if it declares one.
std::optional<TypeId> declared_type(const SemSpec& s, std::uint32_t node, StringId role) {
  const TypeId t = s.node(node).type;
  if (t == format::kNone) return std::nullopt;
  for (const format::SchemaRecord& schema : s.table().schemas()) {
    if (schema.type != t) continue;
    for (const format::RoleRecord& r : s.table().roles(schema)) {
      if (r.name == role && r.type != format::kNone) return r.type;
    }
  }
  return std::nullopt;
}

// Whether a filler says anything: a string, an ontology type more specific than the role's
// declared one, or a schema with such a filler somewhere inside. Constructions are form.
bool informative(const SemSpec& s, std::uint32_t parent, StringId role, std::uint32_t n,
                 int depth) {
  const SemSpec::Node& node = s.node(n);
  if (node.value) return true;
  const std::string_view lattice = s.lattice(n);
  if (lattice == "ontology") return declared_type(s, parent, role) != node.type;
  if (lattice != "schema" || depth > 12) return false;
  for (const auto& [r, target] : node.roles) {
    if (informative(s, n, r, target, depth + 1)) return true;
  }
  return false;
}

std::string label(const SemSpec& s, std::uint32_t n) {
  const SemSpec::Node& node = s.node(n);
  if (node.value) return "\"" + *node.value + "\"";
  if (s.lattice(n) == "ontology") return "@" + std::string(s.type_name(n));
  return std::string(s.type_name(n)) + " #" + std::to_string(n);
}

// The meaning below a node as an indented tree; a node met again is named, not repeated.
void meaning_lines(std::ostream& o, const SemSpec& s, std::uint32_t n, int depth,
                   std::vector<bool>& shown) {
  for (const auto& [role, target] : s.node(n).roles) {
    if (!informative(s, n, role, target, 0)) continue;
    o << std::string(2 * static_cast<std::size_t>(depth), ' ') << s.role_name(role) << ": "
      << label(s, target);
    if (s.lattice(target) == "schema" && shown[target]) {
      o << " (as above)\n";
      continue;
    }
    o << '\n';
    if (s.lattice(target) == "schema") {
      shown[target] = true;
      meaning_lines(o, s, target, depth + 1, shown);
    }
  }
}

}  // namespace

std::string tree_text(const Table& table, const AnalysisResult& r, const reply::Replies& words) {
  if (r.analyses.empty()) return "  " + chat_text(words, "tree_none") + "\n";
  const Analysis& best = r.analyses.front();
  std::ostringstream o;
  for (std::uint32_t root : best.roots)
    tree_lines(o, table, words, r, best, root, 0);
  return o.str();
}

std::string semspec_text(const SemSpec& s) {
  if (s.empty()) return "  -\n";
  std::ostringstream o;
  std::vector<bool> shown(s.size(), false);
  shown[SemSpec::root()] = true;
  o << "  " << s.type_name(SemSpec::root()) << '\n';
  meaning_lines(o, s, SemSpec::root(), 2, shown);
  return o.str();
}

std::string why_text(const Table& table, const Turn& turn) {
  const reply::Replies words = reply::load_replies(table);
  std::ostringstream o;
  const AnalysisResult& r = turn.analysis;
  const std::string result = chat_text(words, r.ok        ? "why_complete"
                                              : r.partial ? "why_partial"
                                                          : "why_none");
  o << chat_text(words, "why_analysis", {{"input", turn.input}, {"result", result}});
  if (!r.analyses.empty())
    o << chat_text(words, "why_cost", {{"cost", fixed(r.analyses.front().cost, 2)}});
  o << '\n';
  for (std::uint32_t p : r.unknown_words) {
    const TextFields at{{"word", r.tokens[p].text}, {"position", std::to_string(p + 1)}};
    o << "  " << chat_text(words, "why_unknown_word", at) << '\n';
  }
  if (!r.error.empty()) o << "  " << r.error << '\n';
  if (!r.analyses.empty()) {
    o << chat_text(words, "why_tree") << '\n' << tree_text(table, r, words);
    o << chat_text(words, "why_semspec") << '\n' << semspec_text(r.analyses.front().semspec);
  }
  const nlohmann::json& nt = turn.outcome.ntuple.is_object() ? turn.outcome.ntuple : turn.ntuple;
  o << chat_text(words, "why_ntuple") << '\n' << json_text(nt, 2) << '\n';
  return o.str();
}

std::string json_text(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string chat_text(const reply::Replies& replies, std::string_view key,
                      const TextFields& fields) {
  std::string text = reply::word(replies, "chat", key);
  if (text.empty()) return std::string(key);
  for (std::size_t at = text.find("\\n"); at != std::string::npos; at = text.find("\\n", at))
    text.replace(at, 2, "\n");
  for (const auto& [name, value] : fields) {
    const std::string slot = "{" + std::string(name) + "}";
    for (std::size_t at = text.find(slot); at != std::string::npos;
         at = text.find(slot, at + value.size())) {
      text.replace(at, slot.size(), value);
    }
  }
  return text;
}

}  // namespace construe::dialog
