// The template compiler (docs/templates.md): reads the template file line by line into a
// TemplateSet (ecgc/template_set.hpp), resolving every type and checking every role path,
// group and map name on the way; lower_templates.cpp writes it into the table.
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>

#include "construe/text/strings.hpp"
#include "ecgc/template_set.hpp"
#include "ecgc/templates.hpp"

namespace ecgc {

using construe::text::trim;
namespace {

using nlohmann::json;
namespace fmt = construe::format;

struct Line {
  std::string_view text;  // trimmed
  bool indented = false;
  std::uint32_t offset = 0;  // byte offset of the trimmed text in the file
};

std::vector<Line> split_lines(std::string_view file) {
  std::vector<Line> lines;
  std::size_t pos = 0;
  while (pos <= file.size()) {
    std::size_t end = file.find('\n', pos);
    if (end == std::string_view::npos) end = file.size();
    std::string_view raw = file.substr(pos, end - pos);
    std::string_view t = trim(raw);
    Line l;
    l.text = t;
    l.indented = !raw.empty() && (raw.front() == ' ' || raw.front() == '\t');
    l.offset = static_cast<std::uint32_t>(pos + (t.empty() ? 0 : t.data() - raw.data()));
    lines.push_back(l);
    if (end == file.size()) break;
    pos = end + 1;
  }
  return lines;
}

// Reads one JSON value from the front of `s`; returns its length or 0.
std::size_t json_extent(std::string_view s) {
  if (s.empty()) return 0;
  char c = s.front();
  if (c == '{' || c == '[') {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      char x = s[i];
      if (in_string) {
        if (x == '\\')
          ++i;
        else if (x == '"')
          in_string = false;
        continue;
      }
      if (x == '"')
        in_string = true;
      else if (x == '{' || x == '[')
        ++depth;
      else if ((x == '}' || x == ']') && --depth == 0)
        return i + 1;
    }
    return 0;
  }
  if (c == '"') {
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i] == '\\')
        ++i;
      else if (s[i] == '"')
        return i + 1;
    }
    return 0;
  }
  std::size_t end = s.find_first_of(" \t");
  return end == std::string_view::npos ? s.size() : end;
}

class TemplateCompiler {
 public:
  TemplateCompiler(const Project& p, const Grammar& g, Diagnostics& d, FileId file)
      : project_(p), g_(g), diags_(d), file_(file) {}

  std::shared_ptr<const TemplateSet> run() {
    std::string_view text = project_.sources.text(file_);
    for (const Line& l : split_lines(text)) {
      line_ = l;
      if (l.text.empty() || l.text.front() == '#') continue;
      if (!l.indented) {
        top_level(l.text);
      } else if (current_map_) {
        map_entry(l.text);
      } else if (current_template_) {
        template_line(l.text);
      } else {
        error("template-syntax", "an indented line outside any template or map");
      }
    }
    check_references();
    if (errors_ > 0) return nullptr;
    auto set = std::make_shared<TemplateSet>();
    set->root_path = root_path_;
    set->root_group = root_group_;
    for (auto& [name, group] : groups_)
      set->groups.push_back(std::move(group));
    for (auto& [name, map] : maps_)
      set->maps.push_back(std::move(map));
    return set;
  }

 private:
  Span span(std::size_t length = 0) const {
    auto len = static_cast<std::uint32_t>(length ? length : line_.text.size());
    return Span{file_, line_.offset, line_.offset + len};
  }
  void error(std::string_view check, std::string message) {
    ++errors_;
    diags_.report(check, span(), std::move(message));
  }

  void top_level(std::string_view t) {
    current_template_ = nullptr;
    current_map_ = nullptr;
    std::vector<std::string_view> w = words(t);
    if (w[0] == "root" && w.size() == 4 && w[2] == "as") {
      if (has_root_) return error("template-syntax", "a second 'root' line");
      has_root_ = true;
      root_path_ = std::string(w[1]);
      root_group_ = std::string(w[3]);
      used_groups_.emplace_back(std::string(w[3]), span());
      return;
    }
    if (w[0] == "template" && (w.size() == 2 || (w.size() == 4 && w[2] == "for"))) {
      Template tpl;
      if (w.size() == 4)
        for_type_ = tpl.for_type = check_type(w[3]);
      else
        for_type_.reset();
      TemplateGroup& group = groups_[std::string(w[1])];
      group.name = std::string(w[1]);
      group.templates.push_back(std::move(tpl));
      current_template_ = &group.templates.back();
      return;
    }
    if (w[0] == "map" && w.size() == 2) {
      auto [it, fresh] = maps_.try_emplace(std::string(w[1]));
      if (!fresh) return error("template-syntax", "a second map named '" + std::string(w[1]) + "'");
      it->second.name = std::string(w[1]);
      current_map_ = &it->second;
      return;
    }
    error("template-syntax",
          "expected 'root PATH as NAME', 'template NAME [for TYPE]' or 'map NAME'");
  }

  static std::vector<std::string_view> words(std::string_view t) {
    std::vector<std::string_view> out;
    while (!t.empty()) {
      std::size_t end = t.find_first_of(" \t");
      out.push_back(t.substr(0, end));
      if (end == std::string_view::npos) break;
      t = trim(t.substr(end));
    }
    return out;
  }

  // A type named in a template: `@ontology`, a schema or a construction.
  std::optional<Type> check_type(std::string_view name) {
    bool ontology = !name.empty() && name.front() == '@';
    std::string_view n = ontology ? name.substr(1) : name;
    std::optional<Type> t = ontology ? g_.find(Lattice::Ontology, n) : g_.find(Lattice::Schema, n);
    if (!t && !ontology) t = g_.find(Lattice::Construction, n);
    if (!t) {
      error("template-unknown-type",
            "'" + std::string(name) + "' is not a " +
                (ontology ? "type of the ontology" : "schema or construction"));
    }
    return t;
  }

  // Checks a path's role steps from the template's `for` type, as far as types are known.
  void check_path(std::string_view path) {
    if (!for_type_ || for_type_->lattice == Lattice::Ontology) return;
    std::optional<Type> cur = for_type_;
    if (path == "self" || path.empty()) return;
    if (path.substr(0, 5) == "self.") path.remove_prefix(5);
    while (!path.empty() && cur && cur->valid() && cur->lattice != Lattice::Ontology) {
      std::size_t dot = path.find('.');
      std::string_view step = path.substr(0, dot);
      path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
      if (!step.empty() && step.front() == '^') return;
      std::optional<Step> s = find_step(g_, *cur, step);
      if (!s) s = find_in_subtypes(*cur, step);
      if (!s) {
        error("template-unknown-role", "'" + std::string(step) + "' is not a role of " +
                                           std::string(g_.name(*cur)) + " or of any type below it");
        return;
      }
      cur = s->type;
    }
  }

  std::optional<Step> find_in_subtypes(Type t, std::string_view role) const {
    for (std::uint32_t i = 0; i < g_.lattice_size(t.lattice); ++i) {
      Type sub{t.lattice, i};
      if (!g_.subtype(sub, t)) continue;
      if (auto s = find_step(g_, sub, role)) return s;
    }
    return std::nullopt;
  }

  // The type a fact compares with: the ontology type of `@name`, else the schema and the
  // construction of the name (a SemSpec node is compared within its own lattice).
  bool fact_types(std::string_view name, TemplateFact& f) {
    if (!name.empty() && name.front() == '@') {
      f.type = check_type(name);
      return f.type.has_value();
    }
    f.type = g_.find(Lattice::Schema, name);
    f.type2 = g_.find(Lattice::Construction, name);
    if (f.type || f.type2) return true;
    check_type(name);  // reports it
    return false;
  }

  // Read as the SemSpec reads facts (SemSpec::check): `==`, then `exists`/`absent`, `is`, `=`.
  std::optional<TemplateFact> parse_fact(std::string_view fact) {
    TemplateFact f;
    auto split = [&](std::string_view op) {
      std::size_t p = fact.find(op);
      if (p == std::string_view::npos) return false;
      f.path = std::string(trim(fact.substr(0, p)));
      f.other = std::string(trim(fact.substr(p + op.size())));
      check_path(f.path);
      return true;
    };
    auto ends_with = [&](std::string_view word) {
      return fact.size() > word.size() && fact.substr(fact.size() - word.size()) == word;
    };
    if (split(" == ")) {
      f.op = fmt::FactOp::Same;
      check_path(f.other);
      return f;
    }
    if (ends_with(" exists") || ends_with(" absent")) {
      f.op = ends_with(" exists") ? fmt::FactOp::Exists : fmt::FactOp::Absent;
      f.path = std::string(trim(fact.substr(0, fact.size() - 7)));
      check_path(f.path);
      return f;
    }
    if (split(" is ")) {
      f.op = fmt::FactOp::Is;
      if (!fact_types(f.other, f)) return std::nullopt;
      f.other.clear();
      return f;
    }
    if (split(" = ")) {
      const std::string& v = f.other;
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') {
        f.op = fmt::FactOp::EqualsText;
        f.other = v.substr(1, v.size() - 2);
        return f;
      }
      f.op = fmt::FactOp::EqualsType;
      if (!fact_types(f.other, f)) return std::nullopt;
      f.other.clear();
      return f;
    }
    error("template-syntax", "cannot read the fact '" + std::string(fact) + "'");
    return std::nullopt;
  }

  std::optional<json> parse_json(std::string_view text) {
    json v = json::parse(text, nullptr, false);
    if (v.is_discarded()) {
      error("template-syntax", "'" + std::string(text) + "' is not a JSON value");
      return std::nullopt;
    }
    return v;
  }

  std::optional<TemplateSource> parse_source(std::string_view s) {
    std::vector<std::string_view> w = words(s);
    if (w.size() != 3 || w[1] != "as") {
      error("template-syntax", "expected 'PATH as CONVERSION', found '" + std::string(s) + "'");
      return std::nullopt;
    }
    check_path(w[0]);
    TemplateSource src;
    src.path = std::string(w[0]);
    std::string_view conv = w[2];
    if (conv == "name") {
      src.conversion = fmt::Conversion::Name;
    } else if (conv == "string") {
      src.conversion = fmt::Conversion::String;
    } else if (conv == "number") {
      src.conversion = fmt::Conversion::Number;
    } else if (conv == "bool") {
      src.conversion = fmt::Conversion::Bool;
    } else {
      src.conversion = fmt::Conversion::Group;
      src.group = std::string(conv);
      used_groups_.emplace_back(std::string(conv), span());
    }
    return src;
  }

  void template_line(std::string_view t) {
    Template& tpl = *current_template_;
    if (t.substr(0, 5) == "when ") {
      if (auto fact = parse_fact(trim(t.substr(5)))) tpl.when.push_back(std::move(*fact));
      return;
    }
    std::size_t arrow = t.find("<-");
    std::size_t eq = t.find(" = ");
    if (arrow == std::string_view::npos && eq == std::string_view::npos) {
      return error("template-syntax", "expected 'when FACT', 'FIELD = JSON' or 'FIELD <- SOURCE'");
    }
    if (arrow == std::string_view::npos || (eq != std::string_view::npos && eq < arrow)) {
      std::string_view name = trim(t.substr(0, eq));
      auto value = parse_json(trim(t.substr(eq + 3)));
      if (value) {
        TemplateField field;
        field.name = std::string(name);
        field.constant = std::move(*value);
        tpl.fields.push_back(std::move(field));
      }
      return;
    }
    std::string_view name = trim(t.substr(0, arrow));
    std::string_view rest = trim(t.substr(arrow + 2));
    TemplateField field;
    field.name = std::string(name);
    if (!rest.empty() && rest.front() == '[') {
      std::size_t close = rest.find(']');
      if (close == std::string_view::npos) return error("template-syntax", "a list without ']'");
      field.list = true;
      std::string_view items = rest.substr(1, close - 1);
      while (!trim(items).empty()) {
        std::size_t comma = items.find(',');
        auto src = parse_source(trim(items.substr(0, comma)));
        if (!src) return;
        field.sources.push_back(std::move(*src));
        if (comma == std::string_view::npos) break;
        items = items.substr(comma + 1);
      }
      rest = trim(rest.substr(close + 1));
    } else {
      std::vector<std::string_view> w = words(rest);
      if (w.size() < 3) return error("template-syntax", "expected 'PATH as CONVERSION' after '<-'");
      std::string head = std::string(w[0]) + " " + std::string(w[1]) + " " + std::string(w[2]);
      auto src = parse_source(head);
      if (!src) return;
      field.sources.push_back(std::move(*src));
      rest = trim(rest.substr(static_cast<std::size_t>(w[2].data() + w[2].size() - rest.data())));
    }
    while (!rest.empty()) {
      std::vector<std::string_view> w = words(rest);
      if (w[0] == "required") {
        field.required = true;
        rest = trim(rest.substr(8));
      } else if ((w[0] == "map" || w[0] == "accepts" || w[0] == "skip") && w.size() >= 2) {
        if (w[0] == "map") {
          field.map = std::string(w[1]);
          used_maps_.emplace_back(std::string(w[1]), span());
        } else if (w[0] == "skip") {
          if (auto type = check_type(w[1])) field.skip.push_back(*type);
        } else {
          field.accepts = check_type(w[1]);
        }
        rest = trim(rest.substr(static_cast<std::size_t>(w[1].data() + w[1].size() - rest.data())));
      } else if (w[0] == "default") {
        std::string_view v = trim(rest.substr(7));
        std::size_t n = json_extent(v);
        auto value = n ? parse_json(v.substr(0, n)) : std::nullopt;
        if (!value) return;
        field.fallback = std::move(*value);
        rest = trim(v.substr(n));
      } else {
        return error("template-syntax", "unknown option '" + std::string(w[0]) + "'");
      }
    }
    tpl.fields.push_back(std::move(field));
  }

  void map_entry(std::string_view t) {
    std::size_t eq = t.find(" = ");
    if (eq == std::string_view::npos)
      return error("template-syntax", "expected 'KEY = JSON' in a map");
    std::string_view key = trim(t.substr(0, eq));
    auto value = parse_json(trim(t.substr(eq + 3)));
    if (!value) return;
    if (key == "default") {
      current_map_->fallback = std::move(*value);
      return;
    }
    TemplateMapEntry entry;
    if (key.front() == '@') {
      entry.type = check_type(key);
      if (!entry.type) return;
    } else if (key.front() == '"' && key.size() >= 2 && key.back() == '"') {
      entry.text = std::string(key.substr(1, key.size() - 2));
    } else {
      return error("template-syntax", "a map key is @type, \"string\" or default");
    }
    entry.value = std::move(*value);
    current_map_->entries.push_back(std::move(entry));
  }

  void check_references() {
    if (!has_root_) {
      diags_.report("template-syntax", Span{file_, 0, 0},
                    "the template file has no 'root PATH as NAME' line");
      ++errors_;
    }
    for (const auto& [name, at] : used_groups_) {
      if (!groups_.count(name) && name != "name") {
        ++errors_;
        diags_.report("template-unknown-name", at, "no template named '" + name + "'");
      }
    }
    for (const auto& [name, at] : used_maps_) {
      if (!maps_.count(name)) {
        ++errors_;
        diags_.report("template-unknown-name", at, "no map named '" + name + "'");
      }
    }
  }

  const Project& project_;
  const Grammar& g_;
  Diagnostics& diags_;
  FileId file_;
  bool has_root_ = false;
  std::string root_path_, root_group_;
  std::map<std::string, TemplateGroup> groups_;  // sorted by name, as the table holds them
  std::map<std::string, TemplateMap> maps_;
  Template* current_template_ = nullptr;
  TemplateMap* current_map_ = nullptr;
  std::optional<Type> for_type_;
  Line line_;
  std::vector<std::pair<std::string, Span>> used_groups_, used_maps_;
  std::size_t errors_ = 0;
};

}  // namespace

std::shared_ptr<const TemplateSet> compile_templates(const Project& project, const Grammar& grammar,
                                                     Diagnostics& diags) {
  if (!project.templates) return nullptr;
  return TemplateCompiler(project, grammar, diags, *project.templates).run();
}

}  // namespace ecgc
