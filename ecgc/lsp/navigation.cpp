// Go to definition, find references, hover and symbols, all answered from the project's
// symbol index (ecgc/lookup.hpp).
#include <algorithm>
#include <cctype>
#include <sstream>

#include "session.hpp"

namespace ecgc::lsp {
namespace {

constexpr std::size_t kMaxWorkspaceSymbols = 500;

std::string type_name(const Grammar& g, const std::optional<Type>& t) {
  if (!t || !t->valid()) return "untyped";
  std::string name(g.name(*t));
  return t->lattice == Lattice::Ontology ? "@" + name : name;
}

const Occurrence* occurrence_under(Session& s, const json& params, Place& place) {
  std::optional<Place> p = place_of(s, params);
  if (!p) return nullptr;
  place = *p;
  return occurrence_at(p->project->symbols, p->file, p->offset);
}

std::string where(const LoadedProject& p, Span span) {
  if (!span.file.valid()) return "built in";
  LineCol lc = p.project.sources.line_col(span);
  return std::string(p.project.sources.path(span.file)) + ":" + std::to_string(lc.line);
}

// ---- hover texts ---------------------------------------------------------------------------

std::string declared_in(const Grammar& g, Lattice l, std::uint32_t index, std::uint32_t self) {
  if (index == kNoIndex || index == self) return "";
  return " (from " + std::string(g.name(Type{l, index})) + ")";
}

void roles_text(std::ostringstream& out, const Grammar& g, Lattice l, std::uint32_t self,
                const std::vector<RoleInfo>& roles, const char* heading) {
  if (roles.empty()) return;
  out << "\n\n" << heading << ":";
  for (const RoleInfo& r : roles) {
    out << "\n- `" << r.name << "`: " << type_name(g, r.type)
        << declared_in(g, l, r.declared_in, self);
  }
}

std::string parents_text(const Grammar& g, Lattice l, const std::vector<std::uint32_t>& parents) {
  std::string out;
  for (std::uint32_t p : parents) {
    out += (out.empty() ? "" : ", ") + std::string(g.name(Type{l, p}));
  }
  return out;
}

std::string type_hover(const LoadedProject& p, Type t) {
  const Grammar& g = p.grammar;
  std::ostringstream out;
  out << "**" << lattice_name(t.lattice) << "** `" << type_name(g, t) << "`";
  std::vector<std::uint32_t> parents;
  if (t.lattice == Lattice::Construction) {
    const ConstructionInfo& c = g.constructions[t.index];
    if (c.general) out << " (general)";
    parents = c.parents;
  } else if (t.lattice == Lattice::Ontology) {
    parents = g.ontology[t.index].parents;
  } else {
    const auto& list = t.lattice == Lattice::Schema ? g.schemas
                       : t.lattice == Lattice::Map  ? g.maps
                                                    : g.situations;
    parents = list[t.index].parents;
  }
  if (!parents.empty()) out << "\n\nsubcase of " << parents_text(g, t.lattice, parents);
  if (const ast::Definition* def = definition_of(g, t))
    out << "\n\npackage `" << def->package << "`";
  out << "\n\ndeclared at " << where(p, declaration_of(g, t));
  switch (t.lattice) {
    case Lattice::Construction: {
      const ConstructionInfo& c = g.constructions[t.index];
      if (c.constructional_type)
        out << "\n\nconstructional: " << type_name(g, c.constructional_type);
      if (c.form_type) out << "\n\nform: " << type_name(g, c.form_type);
      if (c.meaning_type) out << "\n\nmeaning: " << type_name(g, c.meaning_type);
      if (!c.constituents.empty()) {
        out << "\n\nconstituents:";
        for (const ConstituentInfo& k : c.constituents) {
          std::optional<Type> kt;
          if (k.type != kNoIndex) kt = Type{Lattice::Construction, k.type};
          out << "\n- `" << k.name << "`: " << type_name(g, kt)
              << declared_in(g, Lattice::Construction, k.declared_in, t.index);
        }
      }
      roles_text(out, g, Lattice::Construction, t.index, c.evokes, "evokes");
      if (c.orth) out << "\n\north " << *c.orth;
      break;
    }
    case Lattice::Schema:
      roles_text(out, g, t.lattice, t.index, g.schemas[t.index].roles, "roles");
      break;
    case Lattice::Map:
      roles_text(out, g, t.lattice, t.index, g.maps[t.index].roles, "roles");
      break;
    case Lattice::Situation:
      roles_text(out, g, t.lattice, t.index, g.situations[t.index].roles, "roles");
      break;
    case Lattice::Ontology:
      break;
  }
  return out.str();
}

std::string member_hover(const LoadedProject& p, const Occurrence& o) {
  const Grammar& g = p.grammar;
  std::ostringstream out;
  out << "**" << (o.kind == SymbolKind::Constituent ? "constituent" : "role") << "** `" << o.name
      << "`: " << type_name(g, o.type);
  if (o.owner)
    out << "\n\nin " << lattice_name(o.owner->lattice) << " `" << g.name(*o.owner) << "`";
  out << "\n\ndeclared at " << where(p, o.declaration);
  return out.str();
}

// The word under the cursor: a token lemma, a word form or an orth string's contents.
std::string word_at(std::string_view text, std::uint32_t offset) {
  auto word_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '\'' ||
           (static_cast<unsigned char>(c) & 0x80) != 0;
  };
  std::uint32_t b = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text.size()));
  std::uint32_t e = b;
  while (b > 0 && word_char(text[b - 1]))
    --b;
  while (e < text.size() && word_char(text[e]))
    ++e;
  return std::string(text.substr(b, e - b));
}

std::string lexicon_hover(const LoadedProject& p, const std::string& word) {
  const Grammar& g = p.grammar;
  std::ostringstream out;
  for (const TokenInfo& t : g.tokens) {
    if (t.lemma != word) continue;
    out << "\n- token `" << t.lemma
        << "` :: " << (t.parent == kNoIndex ? "?" : g.name(Type{Lattice::Construction, t.parent}));
    for (const ConstraintInfo& c : t.constraints) {
      std::string chain;
      for (const std::string& part : c.lhs)
        chain += (chain.empty() ? "" : ".") + part;
      bool at =
          c.value_kind == ConstraintInfo::ValueKind::Ontology && !c.value_text.starts_with('@');
      out << " :: " << chain << " <-- " << (at ? "@" : "") << c.value_text;
    }
  }
  for (const WordForm& f : g.word_forms) {
    bool relevant = f.form == word;
    for (const WordAnalysis& a : f.analyses)
      relevant = relevant || a.lemma == word;
    if (!relevant) continue;
    out << "\n- form `" << f.form << "`:";
    for (const WordAnalysis& a : f.analyses)
      out << " " << a.lemma << " " << a.inflection;
  }
  std::string entries = out.str();
  return entries.empty() ? "" : "**lexicon** `" + word + "`" + entries;
}

// ---- symbols ---------------------------------------------------------------------------------

// LSP SymbolKind values.
int symbol_kind(ast::DefinitionKind k) {
  switch (k) {
    case ast::DefinitionKind::Construction:
      return 5;  // Class
    case ast::DefinitionKind::Schema:
      return 23;  // Struct
    case ast::DefinitionKind::Map:
      return 11;  // Interface
    case ast::DefinitionKind::Situation:
      return 2;  // Module
  }
  return 5;
}

json symbol_json(const LineMap& map, const std::string& name, int kind, Span range,
                 Span selection) {
  return {{"name", name.empty() ? std::string("?") : name},
          {"kind", kind},
          {"range", range_json(map, range.begin, std::max(range.end, selection.end))},
          {"selectionRange", range_json(map, selection.begin, selection.end)}};
}

json definition_symbols(const LineMap& map, const ast::Definition& def) {
  json children = json::array();
  for (const ast::Block* b : {&def.body, &def.constructional, &def.form, &def.meaning}) {
    for (const ast::Role& r : b->roles)
      children.push_back(symbol_json(map, r.name.text, 8, r.span, r.name.span));
    for (const ast::Evoke& e : b->evokes)
      children.push_back(symbol_json(map, e.as.text, 13, e.span, e.as.span));
    for (const ast::Constituent& k : b->constituents)
      children.push_back(symbol_json(map, k.name.text, 7, k.span, k.name.span));
  }
  json j = symbol_json(map, def.name.text, symbol_kind(def.kind), def.span, def.name.span);
  j["children"] = children;
  return j;
}

bool contains_folded(std::string_view haystack, std::string_view needle) {
  auto it = std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end(),
                        [](char a, char b) {
                          return std::tolower(static_cast<unsigned char>(a)) ==
                                 std::tolower(static_cast<unsigned char>(b));
                        });
  return it != haystack.end();
}

}  // namespace

json definition(Session& s, const json& params) {
  Place place;
  const Occurrence* o = occurrence_under(s, params, place);
  if (!o || !o->declaration.file.valid()) return nullptr;
  return location_json(s, *place.project, o->declaration);
}

json references(Session& s, const json& params) {
  Place place;
  const Occurrence* o = occurrence_under(s, params, place);
  if (!o) return nullptr;
  bool with_declaration = true;
  if (params.contains("context")) {
    with_declaration = params["context"].value("includeDeclaration", true);
  }
  json out = json::array();
  for (const Occurrence* r : references_to(place.project->symbols, *o)) {
    if (r->declares && !with_declaration) continue;
    out.push_back(location_json(s, *place.project, r->at));
  }
  return out;
}

json hover(Session& s, const json& params) {
  Place place;
  const Occurrence* o = occurrence_under(s, params, place);
  if (!place.project) return nullptr;
  const LoadedProject& p = *place.project;
  std::string text;
  if (o) {
    text = o->kind == SymbolKind::Type && o->type ? type_hover(p, *o->type) : member_hover(p, *o);
  } else {
    text = lexicon_hover(p, word_at(p.project.sources.text(place.file), place.offset));
  }
  if (text.empty()) return nullptr;
  json result = {{"contents", {{"kind", "markdown"}, {"value", text}}}};
  if (o) result["range"] = range_json(line_map(s, p, place.file), o->at.begin, o->at.end);
  return result;
}

json document_symbols(Session& s, const json& params) {
  json tmp = params;
  tmp["position"] = {{"line", 0}, {"character", 0}};
  std::optional<Place> place = place_of(s, tmp);
  json out = json::array();
  if (!place) return out;
  const Project& project = place->project->project;
  LineMap map = line_map(s, *place->project, place->file);
  for (const ImportGroup& group : project.groups) {
    for (const ast::GrammarFile& f : group.files) {
      if (f.file != place->file) continue;
      for (const ast::Definition& def : f.definitions)
        out.push_back(definition_symbols(map, def));
    }
  }
  for (const ast::OntologyFile& f : project.ontologies) {
    if (f.file != place->file) continue;
    for (const ast::OntologyType& t : f.types)
      out.push_back(symbol_json(map, t.name.text, 26, t.span, t.name.span));  // TypeParameter
  }
  for (const ast::TokenFile& f : project.tokens) {
    if (f.file != place->file) continue;
    for (const ast::TokenEntry& e : f.entries) {
      out.push_back(symbol_json(map, e.lemma.text + " :: " + e.parent.text, 14, e.span,
                                e.lemma.span));  // Constant
    }
  }
  return out;
}

json workspace_symbols(Session& s, const json& params) {
  std::string query = params.value("query", std::string());
  json out = json::array();
  for (const auto& p : s.projects) {
    for (const Occurrence& o : p->symbols.occurrences) {
      if (!o.declares || o.kind != SymbolKind::Type || !contains_folded(o.name, query)) continue;
      if (out.size() == kMaxWorkspaceSymbols) return out;
      int kind = o.type->lattice == Lattice::Construction ? 5
                 : o.type->lattice == Lattice::Ontology   ? 26
                                                          : 23;
      out.push_back({{"name", o.name},
                     {"kind", kind},
                     {"containerName", std::string(lattice_name(o.type->lattice))},
                     {"location", location_json(s, *p, o.at)}});
    }
  }
  return out;
}

std::optional<Place> place_of(Session& s, const json& params) {
  std::optional<std::string> path =
      path_from_uri(params.at("textDocument").at("uri").get<std::string>());
  std::optional<Position> pos = position_from_json(params.at("position"));
  if (!path || !pos) return std::nullopt;
  Place place;
  place.path = normal_path(*path);
  std::optional<std::size_t> index = project_for(s, place.path);
  if (!index) return std::nullopt;
  place.project = s.projects[*index].get();
  place.file = place.project->file(place.path);
  place.offset = line_map(s, *place.project, place.file).offset(*pos);
  return place;
}

LineMap line_map(const Session& s, const LoadedProject& p, FileId file) {
  return LineMap(p.project.sources.text(file), s.encoding);
}

json location_json(const Session& s, const LoadedProject& p, Span span) {
  LineMap map = line_map(s, p, span.file);
  return {{"uri", uri_from_path(normal_path(p.project.sources.path(span.file)))},
          {"range", range_json(map, span.begin, span.end)}};
}

}  // namespace ecgc::lsp
