// The n-tuple templates as ecgc compiles them (docs/templates.md): every type resolved, every
// group and map name checked. The lowering writes them as the table's template records
// (construe/table_format.hpp, TemplateSetRecord and after).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "construe/table_format.hpp"
#include "ecgc/grammar.hpp"

namespace ecgc {

struct TemplateFact {
  construe::format::FactOp op = construe::format::FactOp::Exists;
  std::string path;
  std::string other;  // EqualsText: the string; Same: the second path
  // Is, EqualsType: the ontology type (`@name`), or the schema and the construction of the
  // name (either may be missing).
  std::optional<Type> type, type2;
};

struct TemplateSource {
  std::string path;
  construe::format::Conversion conversion = construe::format::Conversion::Name;
  std::string group;  // Conversion::Group
};

struct TemplateField {
  std::string name;  // dotted
  std::optional<nlohmann::json> constant, fallback;
  bool list = false, required = false;
  std::string map;  // "" for none
  std::optional<Type> accepts;
  std::vector<Type> skip;
  std::vector<TemplateSource> sources;
};

struct Template {
  std::optional<Type> for_type;
  std::vector<TemplateFact> when;
  std::vector<TemplateField> fields;
};

struct TemplateGroup {
  std::string name;
  std::vector<Template> templates;  // in file order
};

struct TemplateMapEntry {
  std::optional<Type> type;  // `@type = ...`
  std::string text;          // `"text" = ...`
  nlohmann::json value;
};

struct TemplateMap {
  std::string name;
  std::vector<TemplateMapEntry> entries;
  std::optional<nlohmann::json> fallback;
};

struct TemplateSet {
  std::string root_path, root_group;
  std::vector<TemplateGroup> groups;  // sorted by name
  std::vector<TemplateMap> maps;      // sorted by name
};

}  // namespace ecgc
