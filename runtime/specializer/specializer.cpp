#include "construe/specializer/specializer.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <optional>
#include <unordered_map>

namespace construe {

using nlohmann::json;

struct Specializer::Program {
  using Conv = format::Conversion;
  struct Source {
    std::string path;
    Conv conv = Conv::Name;
    std::size_t group = 0;
  };
  struct Fact {
    format::FactOp op = format::FactOp::Exists;
    std::string path, other;
    TypeId type = format::kNone, type2 = format::kNone;
  };
  struct Field {
    std::vector<std::string> name;
    std::optional<json> constant;
    std::vector<Source> sources;
    bool list = false;
    std::optional<std::size_t> map;
    std::optional<json> fallback;
    bool required = false;
    std::string accepts;
    std::vector<TypeId> skip;  // nodes of exactly these types carry no information
  };
  struct Template {
    std::optional<TypeId> for_type;
    std::vector<Fact> when;
    std::vector<Field> fields;
  };
  struct Group {
    std::string name;
    std::vector<Template> templates;
  };
  struct MapEntry {
    std::optional<TypeId> type;
    std::string text;
    json value;
  };
  struct Map {
    std::string name;
    std::vector<MapEntry> entries;
    std::optional<json> fallback;
  };

  const Table* table = nullptr;
  TaskWords task;
  std::string root_path;
  std::size_t root_group = 0;
  std::vector<Group> groups;
  std::vector<Map> maps;
};

namespace {

using Program = Specializer::Program;

// The name a template wrote for a type: `@name` for an ontology type.
std::string written_name(const Table& t, TypeId type) {
  const bool ontology = t.lattice_of(type) == format::Lattice::Ontology;
  return (ontology ? "@" : "") + std::string(t.type_name(type));
}

// The maps `discourse` (general_type, one_takes) and `units` (@unit = metres).
Result<TaskWords, Error> task_words(const Table& t, const std::vector<Program::Map>& maps) {
  TaskWords w;
  for (const Program::Map& m : maps) {
    if (m.name != "discourse") continue;
    for (const Program::MapEntry& e : m.entries) {
      const json& v = e.value;
      if (!e.type && e.text == "general_type" && v.is_string()) {
        w.general_type = v.get<std::string>();
      } else if (!e.type && e.text == "one_takes" && v.is_array()) {
        for (const json& q : v) {
          if (!q.is_string()) return Error{"the templates' map discourse has a bad one_takes"};
          // What "one" takes over is a descriptor's qualifier as the request has it.
          if (!request::parse_name<request::Qualifier>(q.get<std::string>())) {
            return Error{"the templates' map discourse: one_takes names '" + q.get<std::string>() +
                         "', which is not a descriptor qualifier"};
          }
          w.one_takes.push_back(q.get<std::string>());
        }
      } else {
        return Error{"the templates' map discourse has an unusable entry " +
                     (e.type ? written_name(t, *e.type) : e.text)};
      }
    }
  }
  for (const Program::Map& m : maps) {
    if (m.name != "units") continue;
    for (const Program::MapEntry& e : m.entries) {
      const json& v = e.value;
      const bool ontology = e.type && t.lattice_of(*e.type) == format::Lattice::Ontology;
      if (!ontology || !v.is_number() || v.get<double>() <= 0.0) {
        return Error{"the templates' map units gives " +
                     (e.type ? written_name(t, *e.type) : "\"" + e.text + "\"") +
                     " no length in metres"};
      }
      w.units.push_back({std::string(t.type_name(*e.type)), v.get<double>()});
    }
  }
  return w;
}

// Reads the records (validated by Table::open: every index in range, every child after its
// parent) into the Program the specializer runs.
class Loader {
 public:
  explicit Loader(const Table& t) : t_(t) {}

  Result<std::unique_ptr<Program>, Error> run(const format::TemplateSetRecord& set) {
    auto p = std::make_unique<Program>();
    p->table = &t_;
    for (const format::TemplateMapRecord& m : t_.template_maps()) {
      Program::Map map;
      map.name = std::string(t_.str(m.name));
      for (const auto& e : t_.template_map_entries().subspan(m.entries_begin, m.entries_count)) {
        Program::MapEntry entry;
        if (e.type != format::kNone)
          entry.type = e.type;
        else
          entry.text = std::string(t_.str(e.text));
        entry.value = value(e.value);
        map.entries.push_back(std::move(entry));
      }
      map.fallback = optional_value(m.fallback);
      p->maps.push_back(std::move(map));
    }
    for (const format::TemplateGroupRecord& g : t_.template_groups()) {
      Program::Group group{std::string(t_.str(g.name)), {}};
      for (const auto& r : t_.templates().subspan(g.templates_begin, g.templates_count))
        group.templates.push_back(template_of(r));
      p->groups.push_back(std::move(group));
    }
    if (!error_.empty()) return Error{error_};
    auto words = task_words(t_, p->maps);
    if (!words) return words.error();
    p->task = std::move(words).value();
    p->root_path = std::string(t_.str(set.root_path));
    p->root_group = set.root_group;
    return p;
  }

 private:
  static constexpr int kMaxDepth = 64;  // a JSON constant nested deeper is refused

  json value(std::uint32_t i, int depth = 0) {
    const format::TemplateValueRecord& v = t_.template_values()[i];
    using K = format::ValueKind;
    switch (static_cast<K>(v.kind)) {
      case K::Null:
        return nullptr;
      case K::False:
        return false;
      case K::True:
        return true;
      case K::Integer:
        return static_cast<std::int64_t>(v.bits);
      case K::Unsigned:
        return v.bits;
      case K::Float:
        return std::bit_cast<double>(v.bits);
      case K::String:
        return std::string(t_.str(v.text));
      case K::Array:
      case K::Object:
        break;
    }
    const bool object = v.kind == static_cast<std::uint32_t>(K::Object);
    json out = object ? json::object() : json::array();
    if (depth >= kMaxDepth) {
      error_ = "a JSON constant of the templates is nested too deeply";
      return out;
    }
    for (std::uint32_t c = v.children_begin; c < v.children_begin + v.children_count; ++c) {
      const std::uint32_t key = t_.template_values()[c].key;
      if (object)
        out[std::string(key == format::kNone ? "" : t_.str(key))] = value(c, depth + 1);
      else
        out.push_back(value(c, depth + 1));
    }
    return out;
  }
  std::optional<json> optional_value(std::uint32_t i) {
    if (i == format::kNone) return std::nullopt;
    return value(i);
  }

  static std::vector<std::string> split_name(std::string_view name) {
    std::vector<std::string> parts;
    while (!name.empty()) {
      std::size_t dot = name.find('.');
      parts.emplace_back(name.substr(0, dot));
      if (dot == std::string_view::npos) break;
      name = name.substr(dot + 1);
    }
    if (parts.empty()) parts.emplace_back();
    return parts;
  }

  Program::Template template_of(const format::TemplateRecord& r) {
    Program::Template tpl;
    if (r.for_type != format::kNone) tpl.for_type = r.for_type;
    for (const auto& f : t_.template_facts().subspan(r.facts_begin, r.facts_count)) {
      Program::Fact fact;
      fact.op = static_cast<format::FactOp>(f.op);
      fact.path = std::string(t_.str(f.path));
      if (f.other != format::kNone) fact.other = std::string(t_.str(f.other));
      fact.type = f.type;
      fact.type2 = f.type2;
      tpl.when.push_back(std::move(fact));
    }
    for (const auto& f : t_.template_fields().subspan(r.fields_begin, r.fields_count))
      tpl.fields.push_back(field_of(f));
    return tpl;
  }

  Program::Field field_of(const format::TemplateFieldRecord& r) {
    Program::Field f;
    f.name = split_name(t_.str(r.name));
    f.constant = optional_value(r.constant);
    f.fallback = optional_value(r.fallback);
    f.list = (r.flags & format::kFieldList) != 0;
    f.required = (r.flags & format::kFieldRequired) != 0;
    if (r.map != format::kNone) f.map = r.map;
    if (r.accepts != format::kNone) f.accepts = written_name(t_, r.accepts);
    for (std::uint32_t type : t_.template_skips().subspan(r.skips_begin, r.skips_count))
      f.skip.push_back(type);
    for (const auto& s : t_.template_sources().subspan(r.sources_begin, r.sources_count)) {
      Program::Source src;
      src.path = std::string(t_.str(s.path));
      src.conv = static_cast<Program::Conv>(s.conversion);
      if (src.conv == Program::Conv::Group) src.group = s.group;
      f.sources.push_back(std::move(src));
    }
    return f;
  }

  const Table& t_;
  std::string error_;
};

// Applies the templates to one SemSpec. A template whose required field finds nothing does
// not apply; the reasons travel up until a field that is not required absorbs them, or to
// the root, where they become the not_understood n-tuple's `missing`.
class Run {
 public:
  Run(const Program& p, const SemSpec& s) : p_(p), s_(s) {}

  std::optional<json> apply(std::size_t group, std::uint32_t node, std::vector<std::string>& why,
                            int depth = 0) {
    if (depth > 32) return std::nullopt;  // a cycle in the meaning graph: stop
    const Program::Group& g = p_.groups[group];
    bool any_fit = false;
    for (const Program::Template& tpl : g.templates) {
      if (!fits(tpl, node)) continue;
      any_fit = true;
      json out = json::object();
      std::vector<std::string> missing;
      for (const Program::Field& f : tpl.fields)
        fill(out, f, node, g.name, depth, missing);
      if (missing.empty()) return out;
      why.insert(why.end(), missing.begin(), missing.end());
    }
    if (depth == 0) root_fit_ = root_fit_ || any_fit;
    if (!any_fit) why.push_back("no template '" + g.name + "' fits " + s_.describe(node));
    return std::nullopt;
  }

  // Whether a root template fitted (and so a required field failed) in any apply so far.
  bool root_fit() const { return root_fit_; }

 private:
  bool fits(const Program::Template& tpl, std::uint32_t node) const {
    if (tpl.for_type) {
      TypeId t = s_.node(node).type;
      if (t == format::kNone || !p_.table->subtype(t, *tpl.for_type)) return false;
    }
    for (const Program::Fact& f : tpl.when) {
      if (!holds(f, node)) return false;
    }
    return true;
  }

  // A guard, as SemSpec::check reads its text, with the types resolved by ecgc.
  bool holds(const Program::Fact& f, std::uint32_t node) const {
    using Op = format::FactOp;
    const std::vector<std::uint32_t> nodes = s_.select(node, f.path);
    switch (f.op) {
      case Op::Exists:
        return !nodes.empty();
      case Op::Absent:
        return nodes.empty();
      case Op::Same: {
        const std::vector<std::uint32_t> other = s_.select(node, f.other);
        return std::any_of(nodes.begin(), nodes.end(), [&](std::uint32_t x) {
          return std::binary_search(other.begin(), other.end(), x);
        });
      }
      case Op::Is:
        return std::any_of(nodes.begin(), nodes.end(), [&](std::uint32_t n) {
          const TypeId t = s_.node(n).type;
          return p_.table->subtype(t, f.type) || p_.table->subtype(t, f.type2);
        });
      case Op::EqualsText:
        return std::any_of(nodes.begin(), nodes.end(), [&](std::uint32_t n) {
          return s_.node(n).value && *s_.node(n).value == f.other;
        });
      case Op::EqualsType:
        return std::any_of(nodes.begin(), nodes.end(), [&](std::uint32_t n) {
          const TypeId t = s_.node(n).type;
          return t != format::kNone && (t == f.type || t == f.type2);
        });
    }
    return false;
  }

  static void set_path(json& out, const std::vector<std::string>& name, json value) {
    json* at = &out;
    for (std::size_t i = 0; i + 1 < name.size(); ++i) {
      json& next = (*at)[name[i]];
      if (!next.is_object()) next = json::object();
      at = &next;
    }
    (*at)[name.back()] = std::move(value);
  }

  std::optional<json> mapped(const Program::Field& f, std::uint32_t node, json value) const {
    if (!f.map) return value;
    const Program::Map& m = p_.maps[*f.map];
    TypeId t = s_.node(node).type;
    for (const Program::MapEntry& e : m.entries) {
      if (e.type && t != format::kNone && p_.table->subtype(t, *e.type)) return e.value;
      if (!e.type && value.is_string() && value.get<std::string>() == e.text) return e.value;
    }
    return m.fallback;
  }

  std::optional<json> convert(const Program::Source& src, std::uint32_t node, int depth,
                              std::vector<std::string>& why) {
    const SemSpec::Node& n = s_.node(node);
    switch (src.conv) {
      case Program::Conv::Group:
        return apply(src.group, node, why, depth + 1);
      case Program::Conv::Name:
        if (n.value) return json(*n.value);
        if (n.type != format::kNone) return json(std::string(s_.type_name(node)));
        return std::nullopt;
      case Program::Conv::String:
        if (n.value) return json(*n.value);
        return std::nullopt;
      case Program::Conv::Number: {
        if (!n.value) return std::nullopt;
        double v = 0;
        const char* b = n.value->data();
        auto [end, ec] = std::from_chars(b, b + n.value->size(), v);
        if (ec != std::errc() || end != b + n.value->size()) return std::nullopt;
        return json(v);
      }
      case Program::Conv::Bool:
        return json(true);
    }
    return std::nullopt;
  }

  std::optional<json> value_of(const Program::Field& f, const Program::Source& src,
                               std::uint32_t node, int depth, std::vector<std::string>& why) {
    for (std::uint32_t target : s_.select(node, src.path)) {
      TypeId t = s_.node(target).type;
      if (std::find(f.skip.begin(), f.skip.end(), t) != f.skip.end() && !s_.node(target).value)
        continue;
      std::optional<json> v = convert(src, target, depth, why);
      if (v && v->is_object() && v->empty()) v.reset();  // a description with nothing in it
      if (v) v = mapped(f, target, std::move(*v));
      if (v) {
        if (!f.accepts.empty() && v->is_object()) (*v)["_accepts"] = f.accepts;
        return v;
      }
    }
    return std::nullopt;
  }

  // Whether the source's path reaches an informative node (one the field does not skip).
  bool present(const Program::Field& f, const Program::Source& src, std::uint32_t node) const {
    for (std::uint32_t target : s_.select(node, src.path)) {
      const TypeId t = s_.node(target).type;
      const bool skipped = std::find(f.skip.begin(), f.skip.end(), t) != f.skip.end();
      if (!skipped || s_.node(target).value) return true;
    }
    return false;
  }

  void fill(json& out, const Program::Field& f, std::uint32_t node, const std::string& group,
            int depth, std::vector<std::string>& missing) {
    if (f.constant) {
      set_path(out, f.name, *f.constant);
      return;
    }
    std::vector<std::string> why;
    std::optional<json> value;
    if (f.list) {
      // An element with nothing there is left out; one that is there but cannot be
      // specialized (no template fits it) makes the whole list fail rather than vanish.
      json list = json::array();
      bool element_failed = false;
      for (const Program::Source& src : f.sources) {
        if (auto v = value_of(f, src, node, depth, why)) {
          list.push_back(std::move(*v));
        } else if (present(f, src, node)) {
          element_failed = true;
        }
      }
      if (!list.empty() && !element_failed) value = std::move(list);
    } else {
      value = value_of(f, f.sources.front(), node, depth, why);
    }
    if (!value) value = f.fallback;
    if (value) {
      set_path(out, f.name, std::move(*value));
    } else if (f.required) {
      std::string name;
      for (const std::string& part : f.name)
        name += (name.empty() ? "" : ".") + part;
      missing.push_back(group + "." + name + " (from '" + f.sources.front().path + "' of " +
                        s_.describe(node) + ")");
      missing.insert(missing.end(), why.begin(), why.end());
    }
  }

  const Program& p_;
  const SemSpec& s_;
  bool root_fit_ = false;
};

json with_reason(json ntuple, request::Unmatched reason) {
  ntuple["reason"] = std::string(request::name(reason));
  return ntuple;
}

}  // namespace

Specializer::Specializer(std::unique_ptr<Program> p) : program_(std::move(p)) {}
Specializer::~Specializer() = default;
Specializer::Specializer(Specializer&&) noexcept = default;
Specializer& Specializer::operator=(Specializer&&) noexcept = default;

Result<Specializer, Error> Specializer::create(const Table& table) {
  const format::TemplateSetRecord* set = table.template_set();
  if (!set) {
    return Error{
        "the table has no n-tuple templates (the grammar's prefs file sets no TEMPLATE_PATH)"};
  }
  auto p = Loader(table).run(*set);
  if (!p) return p.error();
  return Specializer(std::move(p).value());
}

const TaskWords& Specializer::task() const {
  return program_->task;
}

json Specializer::not_understood(std::string_view utterance, std::vector<std::string> missing) {
  json j{{"predicate_type", "not_understood"},
         {"return_type", "none"},
         {"missing", std::move(missing)}};
  if (!utterance.empty()) j["utterance"] = std::string(utterance);
  return j;
}

json Specializer::specialize(const SemSpec& semspec, std::string_view utterance) const {
  const Program& p = *program_;
  using request::Unmatched;
  if (semspec.empty()) {
    return with_reason(not_understood(utterance, {"an analysis of the utterance"}),
                       Unmatched::no_analysis);
  }
  Run run(p, semspec);
  std::optional<json> result;
  std::vector<std::string> why;
  std::vector<std::uint32_t> roots = semspec.select(SemSpec::root(), p.root_path);
  for (std::uint32_t n : roots) {
    result = run.apply(p.root_group, n, why);
    if (result) break;
  }
  if (!result) {
    if (roots.empty()) why.push_back("nothing at '" + p.root_path + "' of the SemSpec");
    std::vector<std::string> unique;
    for (std::string& w : why) {
      if (std::find(unique.begin(), unique.end(), w) == unique.end())
        unique.push_back(std::move(w));
    }
    const Unmatched reason = roots.empty()    ? Unmatched::no_meaning
                             : run.root_fit() ? Unmatched::required_field
                                              : Unmatched::no_template;
    return with_reason(not_understood(utterance, std::move(unique)), reason);
  }
  if (!utterance.empty()) (*result)["utterance"] = std::string(utterance);
  return *result;
}

void strip_internal(json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (!it.key().empty() && it.key().front() == '_') {
        it = j.erase(it);
      } else {
        strip_internal(*it);
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (json& e : j)
      strip_internal(e);
  }
}

}  // namespace construe
