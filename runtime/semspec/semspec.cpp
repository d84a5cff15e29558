#include "semspec/semspec.hpp"

#include <sstream>

namespace construe {

std::string_view SemSpec::type_name(std::uint32_t n) const {
  TypeId t = nodes_[n].type;
  return t == format::kNone ? std::string_view() : table_->type_name(t);
}

std::string_view SemSpec::lattice(std::uint32_t n) const {
  TypeId t = nodes_[n].type;
  if (t == format::kNone) return "";
  static constexpr std::string_view kNames[] = {"schema", "construction", "map", "situation", "ontology"};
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
      for (const auto& [role, target] : n.roles) roles[std::string(table_->str(role))] = target;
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
  out << "digraph \"" << dot_escape(title) << "\" {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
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
      out << "  n" << i << " -> n" << target << " [label=\"" << dot_escape(table_->str(role)) << "\"];\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace construe
