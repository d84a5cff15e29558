#include "construe/world/world_file.hpp"

#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "construe/world/located_json.hpp"

#ifndef CONSTRUE_SOURCE_WORLDS_DIR
#define CONSTRUE_SOURCE_WORLDS_DIR "corpora/worlds"
#endif

namespace construe::world {

namespace {

using nlohmann::json;

// A field-level defect before it has a line.
struct FieldError {
  std::string pointer;
  std::string message;
};

template <class T>
using Parsed = Result<T, FieldError>;

const char* kind_of(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::discarded:
      return "nothing";
    default:
      return "a number";
  }
}

FieldError wrong_kind(const std::string& at, const char* wanted, const json& v) {
  const std::string what = at.empty() ? "a world file" : "it";
  return {at, what + " must be " + wanted + ", got " + kind_of(v)};
}

// Rejects members not in `known`: a misspelt field would otherwise be silently ignored.
std::optional<FieldError> only_known(const json& obj, const std::string& at,
                                     const std::set<std::string>& known) {
  for (const auto& [key, value] : obj.items()) {
    if (known.contains(key)) continue;
    std::string list;
    for (const std::string& k : known)
      list += (list.empty() ? "" : ", ") + k;
    return FieldError{at + "/" + key, "unknown field '" + key + "' (known: " + list + ")"};
  }
  return std::nullopt;
}

Parsed<double> number_at(const json& obj, const std::string& at, const std::string& key,
                         std::optional<double> fallback) {
  const std::string here = at + "/" + key;
  if (!obj.contains(key)) {
    if (fallback) return *fallback;
    return failure(FieldError{here, "missing field '" + key + "' (a number)"});
  }
  const json& v = obj.at(key);
  if (!v.is_number()) return failure(wrong_kind(here, "a number", v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) return failure(FieldError{here, "it must be a finite number"});
  return d;
}

Parsed<std::string> string_at(const json& obj, const std::string& at, const std::string& key,
                              std::optional<std::string> fallback) {
  const std::string here = at + "/" + key;
  if (!obj.contains(key)) {
    if (fallback) return *fallback;
    return failure(FieldError{here, "missing field '" + key + "' (a string)"});
  }
  const json& v = obj.at(key);
  if (!v.is_string()) return failure(wrong_kind(here, "a string", v));
  return v.get<std::string>();
}

Parsed<Room> parse_room(const json& root) {
  if (!root.contains("room")) return failure(FieldError{"/room", "missing field 'room'"});
  const json& r = root.at("room");
  if (!r.is_object()) return failure(wrong_kind("/room", "an object", r));
  if (auto e = only_known(r, "/room", {"min_x", "max_x", "min_y", "max_y"})) return failure(*e);
  Room room;
  double* fields[] = {&room.min_x, &room.max_x, &room.min_y, &room.max_y};
  const char* names[] = {"min_x", "max_x", "min_y", "max_y"};
  for (std::size_t i = 0; i < 4; ++i) {
    auto v = number_at(r, "/room", names[i], std::nullopt);
    if (!v) return failure(v.error());
    *fields[i] = v.value();
  }
  return room;
}

Parsed<Physics> parse_physics(const json& root) {
  Physics p;
  if (!root.contains("physics")) return p;
  const json& j = root.at("physics");
  if (!j.is_object()) return failure(wrong_kind("/physics", "an object", j));
  const std::pair<const char*, double*> fields[] = {
      {"gravity", &p.gravity},
      {"floor_friction", &p.floor_friction},
      {"contact_friction", &p.contact_friction},
      {"contact_stiffness", &p.contact_stiffness},
      {"contact_damping", &p.contact_damping},
      {"slip_velocity", &p.slip_velocity},
      {"sample_spacing", &p.sample_spacing},
      {"robot_mass", &p.robot_mass},
      {"robot_max_force", &p.robot_max_force},
      {"robot_max_torque", &p.robot_max_torque},
      {"robot_max_speed", &p.robot_max_speed},
      {"robot_max_turn_rate", &p.robot_max_turn_rate},
      {"accuracy", &p.accuracy},
  };
  std::set<std::string> known;
  for (const auto& [name, field] : fields)
    known.insert(name);
  if (auto e = only_known(j, "/physics", known)) return failure(*e);
  for (const auto& [name, field] : fields) {
    auto v = number_at(j, "/physics", name, *field);
    if (!v) return failure(v.error());
    *field = v.value();
  }
  return p;
}

Parsed<BodyKind> parse_body(const json& o, const std::string& at, const std::string& type) {
  auto body = string_at(o, at, "body", type == "robot" ? "robot" : "box");
  if (!body) return failure(body.error());
  if (body.value() == "robot") return BodyKind::robot;
  if (body.value() == "box") return BodyKind::box;
  return failure(
      FieldError{at + "/body", "body must be \"box\" or \"robot\", got \"" + body.value() + "\""});
}

Parsed<ObjectSpec> parse_object(const json& o, const std::string& at, const Physics& physics) {
  if (!o.is_object()) return failure(wrong_kind(at, "an object", o));
  if (auto e =
          only_known(o, at, {"name", "type", "color", "body", "size", "mass", "x", "y", "yaw"})) {
    return failure(*e);
  }
  ObjectSpec spec;
  auto name = string_at(o, at, "name", std::nullopt);
  if (!name) return failure(name.error());
  auto type = string_at(o, at, "type", std::nullopt);
  if (!type) return failure(type.error());
  auto color = string_at(o, at, "color", std::string());
  if (!color) return failure(color.error());
  auto body = parse_body(o, at, type.value());
  if (!body) return failure(body.error());
  spec.name = name.value();
  spec.type = type.value();
  spec.color = color.value();
  spec.body = body.value();
  // Boxes must say how heavy they are; robots default to the physics' robot mass.
  const std::optional<double> default_mass =
      spec.body == BodyKind::robot ? std::optional<double>(physics.robot_mass) : std::nullopt;
  const std::tuple<const char*, double*, std::optional<double>> numbers[] = {
      {"size", &spec.size, std::nullopt}, {"mass", &spec.mass, default_mass},
      {"x", &spec.pose.x, std::nullopt},  {"y", &spec.pose.y, std::nullopt},
      {"yaw", &spec.pose.yaw, 0.0},
  };
  for (const auto& [key, field, fallback] : numbers) {
    auto v = number_at(o, at, key, fallback);
    if (!v) return failure(v.error());
    *field = v.value();
  }
  spec.pose.yaw = radians(spec.pose.yaw);  // files use degrees
  return spec;
}

Parsed<WorldSpec> parse_spec(const json& root) {
  if (!root.is_object()) return failure(wrong_kind("", "an object", root));
  if (auto e = only_known(root, "", {"description", "room", "physics", "objects"}))
    return failure(*e);
  if (root.contains("description") && !root.at("description").is_string())
    return failure(wrong_kind("/description", "a string", root.at("description")));
  WorldSpec spec;
  auto room = parse_room(root);
  if (!room) return failure(room.error());
  auto physics = parse_physics(root);
  if (!physics) return failure(physics.error());
  spec.room = room.value();
  spec.physics = physics.value();
  if (!root.contains("objects")) return failure(FieldError{"/objects", "missing field 'objects'"});
  const json& objects = root.at("objects");
  if (!objects.is_array()) return failure(wrong_kind("/objects", "an array", objects));
  for (std::size_t i = 0; i < objects.size(); ++i) {
    auto o = parse_object(objects.at(i), "/objects/" + std::to_string(i), spec.physics);
    if (!o) return failure(o.error());
    spec.objects.push_back(o.value());
  }
  return spec;
}

}  // namespace

std::string WorldFileError::text() const {
  std::ostringstream out;
  out << source;
  if (line > 0) out << ':' << line;
  if (column > 0) out << ':' << column;
  out << ": error: ";
  if (!pointer.empty()) out << pointer << ": ";
  out << message;
  return out.str();
}

WorldFileResult parse_world(std::string_view text, std::string_view source) {
  auto located = parse_located_json(text);
  if (!located) {
    const JsonSyntaxError& e = located.error();
    return failure(
        WorldFileError{std::string(source), e.line, e.column, "", "not valid JSON: " + e.message});
  }
  const LocatedJson& doc = located.value();
  auto spec = parse_spec(doc.value);
  if (!spec) {
    const FieldError& e = spec.error();
    return failure(
        WorldFileError{std::string(source), doc.line_of(e.pointer), 0, e.pointer, e.message});
  }
  if (auto problem = check_spec(spec.value())) {
    return failure(WorldFileError{std::string(source), doc.line_of(problem->pointer), 0,
                                  problem->pointer, problem->message});
  }
  return spec.value();
}

WorldFileResult load_world(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return failure(WorldFileError{path.string(), 0, 0, "", "cannot open the file"});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_world(text.str(), path.string());
}

std::filesystem::path default_world_path(const std::filesystem::path& exe_dir) {
  const std::filesystem::path built = exe_dir / ".." / "share" / "worlds" / "default.json";
  std::error_code ec;
  if (!exe_dir.empty() && std::filesystem::exists(built, ec)) return built.lexically_normal();
  return std::filesystem::path(CONSTRUE_SOURCE_WORLDS_DIR) / "default.json";
}

}  // namespace construe::world
