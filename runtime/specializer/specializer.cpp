#include "construe/specializer/specializer.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <unordered_map>

namespace construe {

using nlohmann::json;

struct Specializer::Program {
  enum class Conv { Group, Name, String, Number, Bool };
  struct Source {
    std::string path;
    Conv conv = Conv::Name;
    std::size_t group = 0;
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
    std::vector<std::string> when;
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

std::optional<TypeId> find_named_type(const Table& t, std::string_view name) {
  if (!name.empty() && name.front() == '@')
    return t.find_type(format::Lattice::Ontology, name.substr(1));
  if (auto s = t.find_type(format::Lattice::Schema, name)) return s;
  return t.find_type(format::Lattice::Construction, name);
}

// A map's string key as written in the templates ("\"general_type\"") without its quotes.
std::string unquoted(const std::string& key) {
  return key.size() >= 2 && key.front() == '"' ? key.substr(1, key.size() - 2) : key;
}

// The maps `discourse` (general_type, one_takes) and `units` (@unit = metres).
Result<TaskWords, Error> task_words(const json& maps) {
  TaskWords w;
  if (maps.contains("discourse")) {
    for (const json& e : maps.at("discourse").at("entries")) {
      const std::string key = unquoted(e.at("key").get<std::string>());
      const json& v = e.at("value");
      if (key == "general_type" && v.is_string()) {
        w.general_type = v.get<std::string>();
      } else if (key == "one_takes" && v.is_array()) {
        for (const json& q : v)
          w.one_takes.push_back(q.get<std::string>());
      } else {
        return Error{"the templates' map discourse has an unusable entry " + key};
      }
    }
  }
  if (maps.contains("units")) {
    for (const json& e : maps.at("units").at("entries")) {
      const std::string key = e.at("key").get<std::string>();
      const json& v = e.at("value");
      if (key.empty() || key.front() != '@' || !v.is_number() || v.get<double>() <= 0.0)
        return Error{"the templates' map units gives " + key + " no length in metres"};
      w.units.push_back({key.substr(1), v.get<double>()});
    }
  }
  return w;
}

Result<std::unique_ptr<Program>, Error> compile(const Table& t, const json& j) {
  auto p = std::make_unique<Program>();
  p->table = &t;
  auto words = task_words(j.at("maps"));
  if (!words) return words.error();
  p->task = std::move(words).value();
  std::unordered_map<std::string, std::size_t> group_index, map_index;
  for (const auto& [name, _] : j.at("groups").items()) {
    group_index.emplace(name, p->groups.size());
    p->groups.push_back(Program::Group{name, {}});
  }
  for (const auto& [name, m] : j.at("maps").items()) {
    map_index.emplace(name, p->maps.size());
    Program::Map map;
    for (const json& e : m.at("entries")) {
      std::string key = e.at("key");
      Program::MapEntry entry;
      if (key.front() == '@') {
        entry.type = find_named_type(t, key);
        if (!entry.type)
          return Error{"the templates' map " + name + " names " + key + ", which the table lacks"};
      } else {
        entry.text = key.substr(1, key.size() - 2);
      }
      entry.value = e.at("value");
      map.entries.push_back(std::move(entry));
    }
    if (m.contains("default")) map.fallback = m.at("default");
    p->maps.push_back(std::move(map));
  }
  auto group_of = [&](const std::string& name) -> Result<std::size_t, Error> {
    auto it = group_index.find(name);
    if (it == group_index.end()) return Error{"the templates use an undefined group " + name};
    return it->second;
  };
  for (const auto& [name, templates] : j.at("groups").items()) {
    Program::Group& g = p->groups[group_index.at(name)];
    for (const json& tj : templates) {
      Program::Template tpl;
      if (!tj.at("for").is_null()) {
        tpl.for_type = find_named_type(t, tj.at("for").get<std::string>());
        if (!tpl.for_type) {
          return Error{"template " + name + " is for " + tj.at("for").get<std::string>() +
                       ", which the table lacks"};
        }
      }
      for (const json& w : tj.at("when"))
        tpl.when.push_back(w.get<std::string>());
      for (const json& fj : tj.at("fields")) {
        Program::Field f;
        for (const json& part : fj.at("name"))
          f.name.push_back(part.get<std::string>());
        if (fj.contains("const")) {
          f.constant = fj.at("const");
        } else {
          f.list = fj.at("list").get<bool>();
          f.required = fj.at("required").get<bool>();
          if (fj.contains("default")) f.fallback = fj.at("default");
          if (fj.contains("accepts")) f.accepts = fj.at("accepts").get<std::string>();
          if (fj.contains("map")) f.map = map_index.at(fj.at("map").get<std::string>());
          for (const json& sk : fj.value("skip", json::array())) {
            auto type = find_named_type(t, sk.get<std::string>());
            if (!type)
              return Error{"a template skips " + sk.get<std::string>() + ", which the table lacks"};
            f.skip.push_back(*type);
          }
          for (const json& sj : fj.at("sources")) {
            Program::Source s;
            s.path = sj.at("path").get<std::string>();
            std::string conv = sj.at("conv");
            s.conv = conv == "name"     ? Program::Conv::Name
                     : conv == "string" ? Program::Conv::String
                     : conv == "number" ? Program::Conv::Number
                     : conv == "bool"   ? Program::Conv::Bool
                                        : Program::Conv::Group;
            if (s.conv == Program::Conv::Group) {
              auto gi = group_of(sj.at("group").get<std::string>());
              if (!gi) return gi.error();
              s.group = gi.value();
            }
            f.sources.push_back(std::move(s));
          }
        }
        tpl.fields.push_back(std::move(f));
      }
      g.templates.push_back(std::move(tpl));
    }
  }
  p->root_path = j.at("root").at("path").get<std::string>();
  auto root = group_of(j.at("root").at("group").get<std::string>());
  if (!root) return root.error();
  p->root_group = root.value();
  return p;
}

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
    if (!any_fit) why.push_back("no template '" + g.name + "' fits " + s_.describe(node));
    return std::nullopt;
  }

 private:
  bool fits(const Program::Template& tpl, std::uint32_t node) const {
    if (tpl.for_type) {
      TypeId t = s_.node(node).type;
      if (t == format::kNone || !p_.table->subtype(t, *tpl.for_type)) return false;
    }
    for (const std::string& w : tpl.when) {
      if (s_.check(node, w)) return false;
    }
    return true;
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
};

}  // namespace

Specializer::Specializer(std::unique_ptr<Program> p) : program_(std::move(p)) {}
Specializer::~Specializer() = default;
Specializer::Specializer(Specializer&&) noexcept = default;
Specializer& Specializer::operator=(Specializer&&) noexcept = default;

Result<Specializer, Error> Specializer::create(const Table& table) {
  auto bytes = table.templates();
  if (bytes.empty()) {
    return Error{
        "the table has no n-tuple templates (the grammar's prefs file sets no TEMPLATE_PATH)"};
  }
  json j = json::parse(reinterpret_cast<const char*>(bytes.data()),
                       reinterpret_cast<const char*>(bytes.data()) + bytes.size(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("version", 0) != 1) {
    return Error{"the table's template section is not a compiled template set of version 1"};
  }
  try {
    auto p = compile(table, j);
    if (!p) return p.error();
    return Specializer(std::move(p).value());
  } catch (const json::exception& e) {
    return Error{std::string("the table's template section is malformed: ") + e.what()};
  }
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
  if (semspec.empty()) return not_understood(utterance, {"an analysis of the utterance"});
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
    return not_understood(utterance, std::move(unique));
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
