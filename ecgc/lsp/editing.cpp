// Completion and code actions: what may be written at the cursor (type names after
// `subcase of`, `:` and `evokes`, role names after a dotted chain, check ids in a
// suppression comment), and the quick fixes of the checks with an obvious one.
#include <algorithm>
#include <regex>

#include "ecgc/checks.hpp"
#include "ecgc/suggest.hpp"
#include "ecgc/suppress.hpp"
#include "session.hpp"

namespace ecgc::lsp {
namespace {

constexpr std::size_t kMaxCompletions = 1000;

// LSP CompletionItemKind values.
constexpr int kField = 5, kClass = 7, kStruct = 22, kEnumMember = 20, kKeyword = 14;

struct Completions {
  json items = json::array();
  void add(std::string label, int kind, std::string detail) {
    if (items.size() < kMaxCompletions) {
      items.push_back({{"label", std::move(label)}, {"kind", kind}, {"detail", std::move(detail)}});
    }
  }
};

void add_lattice(Completions& c, const Grammar& g, Lattice l) {
  int kind = l == Lattice::Construction ? kClass : l == Lattice::Ontology ? kEnumMember : kStruct;
  for (std::uint32_t i = 0; i < g.lattice_size(l); ++i) {
    c.add(std::string(g.name(Type{l, i})), kind, std::string(lattice_name(l)));
  }
}

// The text of the cursor's line before the cursor, and of the lines above it.
struct Before {
  std::string_view line;
  std::string_view text;
};

Before text_before(std::string_view text, std::uint32_t offset) {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text.size()));
  std::string_view upto = text.substr(0, offset);
  std::size_t nl = upto.find_last_of("\r\n");
  std::string_view line = nl == std::string_view::npos ? upto : upto.substr(nl + 1);
  return {line, upto};
}

// The lattice of the definition being written above the cursor (`construction X`, ...).
Lattice enclosing_lattice(std::string_view above) {
  static const std::regex kHeader(
      R"((^|\n)[ \t]*(general[ \t]+|abstract[ \t]+|feature[ \t]+|semantic[ \t]+)?(construction|schema|map|situation)[ \t])");
  std::string_view tail = above.substr(above.size() > 20000 ? above.size() - 20000 : 0);
  std::string kind;
  for (std::cregex_iterator it(tail.begin(), tail.end(), kHeader), end; it != end; ++it)
    kind = (*it)[3].str();
  if (kind == "schema") return Lattice::Schema;
  if (kind == "map") return Lattice::Map;
  if (kind == "situation") return Lattice::Situation;
  return Lattice::Construction;
}

// Whether the nearest section keyword above is `constituents`.
bool in_constituents(std::string_view above) {
  static const std::regex kSection(
      R"((^|\n)[ \t]*(constituents|roles|evokes|constraints|constructional|form|meaning)\b)");
  std::string_view tail = above.substr(above.size() > 20000 ? above.size() - 20000 : 0);
  std::string last;
  for (std::cregex_iterator it(tail.begin(), tail.end(), kSection), end; it != end; ++it)
    last = (*it)[2].str();
  return last == "constituents";
}

void chain_completions(Completions& c, const Place& place, std::string_view chain_text,
                       std::string_view line) {
  const LoadedProject& p = *place.project;
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = chain_text.find('.', start);
    if (dot == std::string_view::npos) break;
    parts.emplace_back(chain_text.substr(start, dot - start));
    start = dot + 1;
  }
  if (!parts.empty() && parts.front() == "self") parts.erase(parts.begin());
  std::optional<Type> context;
  static const std::regex kTokenLine(R"(^\s*\S+\s*::\s*([A-Za-z_][\w-]*)\s*::)");
  std::cmatch m;
  std::string l(line);
  if (std::regex_search(l.c_str(), m, kTokenLine)) {
    context = p.grammar.find(Lattice::Construction, m[1].str());  // a token line's parent
  } else {
    context = definition_at(p.project, p.grammar, place.file, place.offset);
  }
  if (!context) return;
  ChainResolution r = resolve_chain(p.grammar, *context, parts);
  if (!r.ok || !r.type) return;
  std::vector<std::string> names = step_names(p.grammar, *r.type);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  for (const std::string& n : names) {
    std::optional<Step> step = find_step(p.grammar, *r.type, n);
    std::string detail = "untyped";
    if (step && step->type && step->type->valid()) {
      detail = (step->type->lattice == Lattice::Ontology ? "@" : "") +
               std::string(p.grammar.name(*step->type));
    }
    c.add(n, kField, detail);
  }
}

// ---- code actions ----------------------------------------------------------------------

std::vector<std::string_view> names_of(const Grammar& g, std::initializer_list<Lattice> lattices) {
  std::vector<std::string_view> out;
  for (Lattice l : lattices) {
    for (std::uint32_t i = 0; i < g.lattice_size(l); ++i)
      out.push_back(g.name(Type{l, i}));
  }
  return out;
}

json quick_fix(const std::string& title, const std::string& uri, const json& range,
               const std::string& new_text, const json& diagnostic) {
  return {{"title", title},
          {"kind", "quickfix"},
          {"diagnostics", json::array({diagnostic})},
          {"isPreferred", true},
          {"edit",
           {{"changes", {{uri, json::array({json{{"range", range}, {"newText", new_text}}})}}}}}};
}

std::optional<json> fix_for(const Session& s, const LoadedProject& p, FileId file,
                            const std::string& uri, const json& d) {
  // The code the client sends back is the check's id: read through the catalogue.
  std::optional<CheckId> code;
  if (d.contains("code") && d["code"].is_string())
    code = find_check_id(d["code"].get<std::string>());
  std::string message = d.value("message", std::string());
  const Grammar& g = p.grammar;
  if (code == CheckId::FileWithoutPackage) {
    // The fix keeps the meaning: the package the file inherits, written out.
    static const std::regex kInherited(R"(previous file \('([^']+)'\))");
    std::smatch m;
    if (!std::regex_search(message, m, kInherited)) return std::nullopt;
    json start = {{"line", 0}, {"character", 0}};
    return quick_fix("Add 'package " + m[1].str() + "'", uri, {{"start", start}, {"end", start}},
                     "package " + m[1].str() + "\n", d);
  }
  if (code != CheckId::UndefinedType && code != CheckId::UnknownOntologyType &&
      code != CheckId::UnknownRole) {
    return std::nullopt;
  }
  std::optional<Position> b = position_from_json(d.at("range").at("start"));
  std::optional<Position> e = position_from_json(d.at("range").at("end"));
  if (!b || !e) return std::nullopt;
  LineMap map = line_map(s, p, file);
  std::string_view text = p.project.sources.text(file);
  std::uint32_t from = map.offset(*b), to = std::max(from, map.offset(*e));
  std::string wrong(text.substr(from, to - from));
  if (!wrong.empty() && wrong.front() == '@') wrong.erase(0, 1), ++from;
  std::string replacement;
  if (code == CheckId::UnknownRole) {
    static const std::regex kMeant(R"(did you mean '([^']+)')");
    std::smatch m;
    if (std::regex_search(message, m, kMeant)) replacement = m[1].str();
  } else if (code == CheckId::UnknownOntologyType) {
    replacement = nearest_name(wrong, names_of(g, {Lattice::Ontology}));
  } else {
    replacement = nearest_name(wrong, names_of(g, {Lattice::Construction, Lattice::Schema,
                                                   Lattice::Map, Lattice::Situation}));
  }
  if (replacement.empty() || wrong.find_first_of(" \t\n") != std::string::npos) return std::nullopt;
  return quick_fix("Change '" + wrong + "' to '" + replacement + "'", uri,
                   range_json(map, from, to), replacement, d);
}

}  // namespace

json completion(Session& s, const json& params) {
  std::optional<Place> place = place_of(s, params);
  Completions c;
  if (!place) return c.items;
  const LoadedProject& p = *place->project;
  const Grammar& g = p.grammar;
  Before before = text_before(p.project.sources.text(place->file), place->offset);
  std::string line(before.line);
  static const std::regex kChain(R"(([A-Za-z_][\w-]*(\.[A-Za-z_][\w-]*)*)\.[\w-]*$)");
  static const std::regex kSubcase(R"(\bsubcase\s+of\s+([\w-]+\s*,\s*)*[\w-]*$)");
  static const std::regex kEvokes(R"(\bevokes\s+[\w-]*$)");
  static const std::regex kOntology(R"(@[\w-]*$)");
  static const std::regex kColon(R"((^|[^:]):\s*[\w-]*$)");
  static const std::regex kTokenParent(R"(^\s*\S+\s*::\s*[\w-]*$)");
  std::smatch m;
  if (ignore_marker_at(line) != std::string::npos) {
    for (const CheckInfo& check : check_catalogue())
      c.add(std::string(check.id), kKeyword, std::string(check.summary));
  } else if (std::regex_search(line, m, kChain)) {
    chain_completions(c, *place, m[0].str(), line);
  } else if (std::regex_search(line, kOntology)) {
    add_lattice(c, g, Lattice::Ontology);
  } else if (std::regex_search(line, kSubcase)) {
    add_lattice(c, g, enclosing_lattice(before.text));
  } else if (std::regex_search(line, kEvokes)) {
    add_lattice(c, g, Lattice::Schema);
  } else if (std::regex_search(line, kTokenParent)) {
    add_lattice(c, g, Lattice::Construction);
  } else if (std::regex_search(line, kColon)) {
    add_lattice(c, g, in_constituents(before.text) ? Lattice::Construction : Lattice::Schema);
  }
  return c.items;
}

json code_actions(Session& s, const json& params) {
  json out = json::array();
  std::string uri = params.at("textDocument").at("uri").get<std::string>();
  json at = params;
  at["position"] = params.at("range").at("start");
  std::optional<Place> place = place_of(s, at);
  if (!place) return out;
  const json context = params.value("context", json::object());
  for (const json& d : context.value("diagnostics", json::array())) {
    if (!d.is_object() || !d.contains("range")) continue;
    if (auto fix = fix_for(s, *place->project, place->file, uri, d)) out.push_back(*fix);
  }
  return out;
}

}  // namespace ecgc::lsp
