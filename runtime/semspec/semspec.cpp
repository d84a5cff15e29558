#include "construe/semspec/semspec.hpp"

#include <algorithm>
#include <sstream>

namespace construe {

std::string_view SemSpec::type_name(std::uint32_t n) const {
  TypeId t = nodes_[n].type;
  return t == format::kNone ? std::string_view() : table_->type_name(t);
}

std::string_view SemSpec::lattice(std::uint32_t n) const {
  TypeId t = nodes_[n].type;
  if (t == format::kNone) return "";
  static constexpr std::string_view kNames[] = {"schema", "construction", "map", "situation",
                                                "ontology"};
  return kNames[table_->types()[t].lattice];
}

bool SemSpec::is_a(std::uint32_t n, std::string_view name) const {
  TypeId t = nodes_[n].type;
  if (t == format::kNone) return false;
  auto super = table_->find_type(table_->lattice_of(t), name);
  return super && table_->subtype(t, *super);
}

std::optional<std::uint32_t> SemSpec::follow(std::uint32_t n, std::string_view role) const {
  for (const auto& [id, target] : nodes_[n].roles) {
    if (table_->str(id) == role) return target;
  }
  return std::nullopt;
}

std::optional<std::uint32_t> SemSpec::at(std::uint32_t from, std::string_view path) const {
  if (nodes_.empty()) return std::nullopt;
  std::uint32_t n = from;
  while (!path.empty()) {
    std::size_t dot = path.find('.');
    std::string_view step = path.substr(0, dot);
    auto next = follow(n, step);
    if (!next) return std::nullopt;
    n = *next;
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
  }
  return n;
}

std::optional<std::uint32_t> SemSpec::at(std::string_view path) const {
  if (path == "root") return nodes_.empty() ? std::nullopt : std::optional<std::uint32_t>(0);
  if (path.substr(0, 5) == "root.") path.remove_prefix(5);
  return at(root(), path);
}

const std::vector<std::vector<std::pair<StringId, std::uint32_t>>>& SemSpec::referrers() const {
  if (referrers_.size() != nodes_.size()) {
    referrers_.assign(nodes_.size(), {});
    for (std::uint32_t n = 0; n < nodes_.size(); ++n) {
      for (const auto& [role, target] : nodes_[n].roles)
        referrers_[target].emplace_back(role, n);
    }
  }
  return referrers_;
}

std::vector<std::uint32_t> SemSpec::select(std::uint32_t from, std::string_view path) const {
  std::vector<std::uint32_t> current;
  if (nodes_.empty() || from >= nodes_.size()) return current;
  current.push_back(from);
  if (path == "self" || path == "root") return current;
  if (path.substr(0, 5) == "self." || path.substr(0, 5) == "root.") path.remove_prefix(5);
  std::vector<std::uint32_t> next;
  while (!path.empty() && !current.empty()) {
    std::size_t dot = path.find('.');
    std::string_view step = path.substr(0, dot);
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
    next.clear();
    if (!step.empty() && step.front() == '^') {
      std::string_view role = step.substr(1);
      const auto& in = referrers();
      for (std::uint32_t n : current) {
        for (const auto& [r, source] : in[n]) {
          if (table_->str(r) == role) next.push_back(source);
        }
      }
    } else {
      for (std::uint32_t n : current) {
        if (auto t = follow(n, step)) next.push_back(*t);
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    current.swap(next);
  }
  return current;
}

bool SemSpec::has_type(std::uint32_t n, std::string_view type) const {
  bool ontology = !type.empty() && type.front() == '@';
  if (ontology) type.remove_prefix(1);
  if ((lattice(n) == "ontology") != ontology) return false;
  return is_a(n, type);
}

std::string SemSpec::describe(std::uint32_t n) const {
  std::string d = "#" + std::to_string(n);
  if (nodes_[n].type != format::kNone) {
    d += std::string(" ") + (lattice(n) == "ontology" ? "@" : "") + std::string(type_name(n));
  }
  if (nodes_[n].value) d += " = \"" + *nodes_[n].value + "\"";
  return d;
}

namespace {

std::string_view trim_view(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<std::string> SemSpec::check(std::uint32_t from, std::string_view fact) const {
  fact = trim_view(fact);
  auto found = [&](const std::vector<std::uint32_t>& nodes) {
    std::string d;
    for (std::uint32_t n : nodes)
      d += (d.empty() ? "" : ", ") + describe(n);
    return d.empty() ? std::string("nothing") : d;
  };
  auto split =
      [&](std::string_view op) -> std::optional<std::pair<std::string_view, std::string_view>> {
    std::size_t p = fact.find(op);
    if (p == std::string_view::npos) return std::nullopt;
    return std::make_pair(trim_view(fact.substr(0, p)), trim_view(fact.substr(p + op.size())));
  };
  auto ends_with = [&](std::string_view word) {
    return fact.size() > word.size() && fact.substr(fact.size() - word.size()) == word;
  };
  if (auto p = split(" == ")) {
    auto a = select(from, p->first), b = select(from, p->second);
    for (std::uint32_t x : a) {
      if (std::binary_search(b.begin(), b.end(), x)) return std::nullopt;
    }
    return "'" + std::string(p->first) + "' (" + found(a) + ") and '" + std::string(p->second) +
           "' (" + found(b) + ") are not the same node";
  }
  if (ends_with(" exists") || ends_with(" absent")) {
    bool want = ends_with(" exists");
    std::string_view path = trim_view(fact.substr(0, fact.size() - 7));
    auto nodes = select(from, path);
    if (nodes.empty() != want) return std::nullopt;
    return "'" + std::string(path) + "' reaches " + found(nodes);
  }
  if (auto p = split(" is ")) {
    auto nodes = select(from, p->first);
    for (std::uint32_t n : nodes) {
      if (has_type(n, p->second)) return std::nullopt;
    }
    return "'" + std::string(p->first) + "' is " + found(nodes) + ", not " +
           std::string(p->second) + " or below";
  }
  if (auto p = split(" = ")) {
    auto nodes = select(from, p->first);
    std::string_view v = p->second;
    for (std::uint32_t n : nodes) {
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') {
        if (nodes_[n].value && *nodes_[n].value == v.substr(1, v.size() - 2)) return std::nullopt;
      } else {
        bool ontology = !v.empty() && v.front() == '@';
        std::string_view name = ontology ? v.substr(1) : v;
        if (type_name(n) == name && (lattice(n) == "ontology") == ontology) return std::nullopt;
      }
    }
    return "'" + std::string(p->first) + "' is " + found(nodes) + ", not " + std::string(v);
  }
  return "cannot read the fact '" + std::string(fact) + "' (use is, =, ==, exists or absent)";
}

nlohmann::json SemSpec::to_json() const {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    nlohmann::json j{{"id", i}};
    if (n.type != format::kNone) {
      j["type"] = std::string(type_name(i));
      j["lattice"] = std::string(lattice(i));
    }
    if (n.flags & format::kNegated) j["negated"] = true;
    if (n.flags & format::kUnidirectional) j["at_most"] = true;
    if (n.value) j["value"] = *n.value;
    if (!n.roles.empty()) {
      nlohmann::json roles = nlohmann::json::object();
      for (const auto& [role, target] : n.roles)
        roles[std::string(table_->str(role))] = target;
      j["roles"] = std::move(roles);
    }
    nodes.push_back(std::move(j));
  }
  return nlohmann::json{{"root", 0}, {"nodes", std::move(nodes)}};
}

namespace {

std::string dot_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::string SemSpec::to_dot(std::string_view title) const {
  std::ostringstream out;
  out << "digraph \"" << dot_escape(title)
      << "\" {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    std::string label = "#" + std::to_string(i);
    if (n.type != format::kNone) {
      label += " " + std::string(lattice(i) == "ontology" ? "@" : "") + std::string(type_name(i));
    }
    if (n.value) label += " = \\\"" + dot_escape(*n.value) + "\\\"";
    std::string_view l = lattice(i);
    const char* style = l == "ontology" ? ", style=rounded" : l == "" ? ", style=dashed" : "";
    out << "  n" << i << " [label=\"" << label << "\"" << style << "];\n";
  }
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    for (const auto& [role, target] : nodes_[i].roles) {
      out << "  n" << i << " -> n" << target << " [label=\"" << dot_escape(table_->str(role))
          << "\"];\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace construe
